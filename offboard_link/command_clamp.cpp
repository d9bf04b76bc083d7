#include "offboard_link/command_clamp.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace nbvscout::link {

namespace {

bool finite_positive(double v) noexcept { return std::isfinite(v) && v > 0.0; }

// Lowers `value` to `cap`, noting whether it changed.
void cap_at(double& value, double cap, bool& changed) noexcept {
  if (value > cap) {
    value = cap;
    changed = true;
  }
}

ClampResult reject(RejectReason r) noexcept { return {ClampOutcome::kRejected, r}; }

ClampResult clamp_path(Command& c, const CommandLimits& lim, const MotionState& cur) noexcept {
  const std::size_t n = c.waypoint_count;
  if (n == 0 || n > kMaxWaypoints) return reject(RejectReason::kEmptyPath);
  std::array<double, kMaxWaypoints> d{};  // d[i]: length of the segment ending at waypoint i
  double px = cur.pose.x;
  double py = cur.pose.y;
  for (std::size_t i = 0; i < n; ++i) {
    const Waypoint& w = c.waypoints[i];
    if (!std::isfinite(w.x_m) || !std::isfinite(w.y_m) || !std::isfinite(w.speed_m_s)) {
      return reject(RejectReason::kNotFinite);
    }
    if (w.speed_m_s < 0.0) return reject(RejectReason::kNegativeSpeed);
    d[i] = std::hypot(w.x_m - px, w.y_m - py);
    px = w.x_m;
    py = w.y_m;
  }
  const double v0 = std::isfinite(cur.speed_m_s) ? std::min(std::fabs(cur.speed_m_s), lim.max_speed_m_s) : 0.0;
  const double two_a = 2.0 * lim.max_accel_m_s2;
  bool changed = false;
  double previous = v0;
  for (std::size_t i = 0; i < n; ++i) {
    double& s = c.waypoints[i].speed_m_s;
    cap_at(s, lim.max_speed_m_s, changed);
    cap_at(s, std::sqrt(previous * previous + two_a * d[i]), changed);
    previous = s;
  }
  double next = 0.0;  // stopped after the last waypoint
  for (std::size_t k = n; k-- > 0;) {
    double& s = c.waypoints[k].speed_m_s;
    cap_at(s, std::sqrt(next * next + two_a * d[k]), changed);
    next = s;
  }
  return {changed ? ClampOutcome::kClamped : ClampOutcome::kAccepted, RejectReason::kNone};
}

ClampResult clamp_rate(double& rate, double angle, const CommandLimits& lim, bool& changed) noexcept {
  if (!std::isfinite(rate)) return reject(RejectReason::kNotFinite);
  if (!finite_positive(rate)) return reject(RejectReason::kZeroRate);
  cap_at(rate, lim.max_turn_rate_rad_s, changed);
  if (angle != 0.0) cap_at(rate, std::sqrt(std::fabs(angle) * lim.max_turn_accel_rad_s2), changed);
  return {};
}

}  // namespace

LimitsError validate(const CommandLimits& l) noexcept {
  if (!finite_positive(l.max_speed_m_s) || l.max_speed_m_s > 5.0) return LimitsError::kSpeed;
  if (!finite_positive(l.max_accel_m_s2) || l.max_accel_m_s2 > 10.0) return LimitsError::kAccel;
  if (!finite_positive(l.max_turn_rate_rad_s) || l.max_turn_rate_rad_s > 10.0) return LimitsError::kTurnRate;
  if (!finite_positive(l.max_turn_accel_rad_s2) || l.max_turn_accel_rad_s2 > 50.0) return LimitsError::kTurnAccel;
  if (!finite_positive(l.max_rotate_angle_rad) || l.max_rotate_angle_rad > 100.0) return LimitsError::kRotateAngle;
  if (l.max_batch == 0) return LimitsError::kBatch;
  if (l.max_averaging == 0) return LimitsError::kAveraging;
  return LimitsError::kOk;
}

std::string_view describe(LimitsError e) noexcept {
  switch (e) {
    case LimitsError::kOk:
      return "ok";
    case LimitsError::kSpeed:
      return "limits.max_speed_m_s must be in (0, 5] m/s";
    case LimitsError::kAccel:
      return "limits.max_accel_m_s2 must be in (0, 10] m/s^2";
    case LimitsError::kTurnRate:
      return "limits.max_turn_rate_rad_s must be in (0, 10] rad/s";
    case LimitsError::kTurnAccel:
      return "limits.max_turn_accel_rad_s2 must be in (0, 50] rad/s^2";
    case LimitsError::kRotateAngle:
      return "limits.max_rotate_angle_rad must be in (0, 100] rad";
    case LimitsError::kBatch:
      return "limits.max_batch must be at least 1";
    case LimitsError::kAveraging:
      return "limits.max_averaging must be at least 1";
  }
  return "unknown";
}

std::string_view describe(RejectReason r) noexcept {
  switch (r) {
    case RejectReason::kNone:
      return "none";
    case RejectReason::kNotFinite:
      return "command holds NaN or infinity";
    case RejectReason::kNegativeSpeed:
      return "waypoint speed is negative";
    case RejectReason::kEmptyPath:
      return "waypoint path is empty or too long";
    case RejectReason::kZeroRate:
      return "turn rate must be positive";
    case RejectReason::kAngleBeyondLimit:
      return "rotation angle beyond max_rotate_angle_rad";
    case RejectReason::kBadSpeedMode:
      return "speed mode must be 1, 5 or 30 scans/s";
    case RejectReason::kZeroCount:
      return "batch and averaging counts must be at least 1";
    case RejectReason::kUnknownKind:
      return "unknown command kind";
  }
  return "unknown";
}

ClampResult clamp_command(Command& c, const CommandLimits& lim, const MotionState& cur) noexcept {
  bool changed = false;
  switch (c.kind) {
    case CommandKind::kStop:
    case CommandKind::kSetContinuous:
    case CommandKind::kRequestRawScan:
      return {};
    case CommandKind::kWaypointPath:
      return clamp_path(c, lim, cur);
    case CommandKind::kRotate: {
      if (!std::isfinite(c.angle_rad)) return reject(RejectReason::kNotFinite);
      if (std::fabs(c.angle_rad) > lim.max_rotate_angle_rad) return reject(RejectReason::kAngleBeyondLimit);
      const ClampResult r = clamp_rate(c.rate_rad_s, c.angle_rad, lim, changed);
      if (r.outcome == ClampOutcome::kRejected) return r;
      break;
    }
    case CommandKind::kView360: {
      const ClampResult r = clamp_rate(c.rate_rad_s, std::numbers::pi / 2.0, lim, changed);
      if (r.outcome == ClampOutcome::kRejected) return r;
      break;
    }
    case CommandKind::kSetSpeedMode:
      if (c.scans_per_s != 1 && c.scans_per_s != 5 && c.scans_per_s != 30) {
        return reject(RejectReason::kBadSpeedMode);
      }
      return {};
    case CommandKind::kSetBatch:
      if (c.batch == 0) return reject(RejectReason::kZeroCount);
      if (c.batch > lim.max_batch) {
        c.batch = lim.max_batch;
        changed = true;
      }
      break;
    case CommandKind::kSetAveraging:
      if (c.averaging == 0) return reject(RejectReason::kZeroCount);
      if (c.averaging > lim.max_averaging) {
        c.averaging = lim.max_averaging;
        changed = true;
      }
      break;
    default:
      return reject(RejectReason::kUnknownKind);
  }
  return {changed ? ClampOutcome::kClamped : ClampOutcome::kAccepted, RejectReason::kNone};
}

}  // namespace nbvscout::link
