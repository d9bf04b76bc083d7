#include "onboard/safety/protective_field.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace nbvscout::safety {

namespace {

constexpr double kMinSpeed = 1e-3;      // m/s: below this the base does not translate
constexpr double kStraightTurn = 1e-6;  // rad: |kappa| * L below this is a straight sweep
constexpr double kApproach = 1e-6;      // m: a path this much nearer a return than the centre approaches it

// Distance from p to the segment [0, L] on the x axis.
double to_segment(core::Vec2 p, double length) noexcept {
  const double x = std::clamp(p.x, 0.0, length);
  return std::hypot(p.x - x, p.y);
}

// Distance from p to the arc leaving the origin along +x and turning left
// (counter-clockwise) with radius rho, for the angle phi_max (<= 2 pi).
double to_left_arc(core::Vec2 p, double rho, double phi_max) noexcept {
  const core::Vec2 c{0.0, rho};
  const double dx = p.x - c.x;
  const double dy = p.y - c.y;
  // The angle swept from the start (which lies at -pi/2 about c) to p.
  double phi = std::atan2(dy, dx) + std::numbers::pi / 2.0;
  if (phi < 0.0) phi += 2.0 * std::numbers::pi;
  if (phi <= phi_max) return std::abs(std::hypot(dx, dy) - rho);
  const core::Vec2 end{rho * std::sin(phi_max), rho - rho * std::cos(phi_max)};
  return std::min(std::hypot(p.x, p.y), std::hypot(p.x - end.x, p.y - end.y));
}

}  // namespace

ProtectiveField::ConfigResult ProtectiveField::configure(const ProtectiveFieldParams& p) noexcept {
  if (!std::isfinite(p.robot_radius_m) || p.robot_radius_m <= 0.0) return ConfigResult::kBadRadius;
  if (!std::isfinite(p.stop_decel_mps2) || p.stop_decel_mps2 <= 0.0) return ConfigResult::kBadDeceleration;
  if (!std::isfinite(p.margin_m) || p.margin_m < 0.0) return ConfigResult::kBadMargin;
  params_ = p;
  return ConfigResult::kOk;
}

double ProtectiveField::sweep_length(double speed_mps, double latency_s) const noexcept {
  const double v = std::abs(speed_mps);
  if (!std::isfinite(v) || v < kMinSpeed) return 0.0;
  return v * v / (2.0 * params_.stop_decel_mps2) + v * std::max(latency_s, 0.0) + params_.margin_m;
}

FieldCheck ProtectiveField::check(std::span<const core::Vec2> points, base::Twist2D commanded,
                                  base::Twist2D measured, double latency_s) const noexcept {
  const double speed = std::max(std::abs(commanded.v), std::abs(measured.v));
  // Direction and curvature from the command; from the measurement while
  // the command is zero and the base still rolls.
  const base::Twist2D& m = std::abs(commanded.v) >= kMinSpeed ? commanded : measured;
  if (std::abs(m.v) < kMinSpeed) return sweep(points, 0.0, 0.0, 0.0, 0.0);
  const double direction = m.v > 0.0 ? 1.0 : -1.0;
  return sweep(points, direction, m.w / m.v, sweep_length(speed, latency_s), 0.0);
}

FieldCheck ProtectiveField::check_straight(std::span<const core::Vec2> points, double bearing_rad,
                                           double length_m) const noexcept {
  return sweep(points, length_m > 0.0 ? 1.0 : 0.0, 0.0, std::max(length_m, 0.0), bearing_rad);
}

FieldCheck ProtectiveField::check_release(std::span<const core::Vec2> points, std::span<const base::Waypoint> path,
                                          const core::Pose2& pose, double tolerance_m, double cruise_speed_mps,
                                          double latency_s) const noexcept {
  for (const base::Waypoint& w : path) {
    const double dx = w.x - pose.x;
    const double dy = w.y - pose.y;
    if (std::hypot(dx, dy) <= tolerance_m) continue;
    const double length = std::min(sweep_length(cruise_speed_mps, latency_s), std::hypot(dx, dy) + params_.margin_m);
    return check_straight(points, std::atan2(dy, dx) - pose.theta, length);
  }
  return check_straight(points, 0.0, 0.0);
}

FieldCheck ProtectiveField::sweep(std::span<const core::Vec2> points, double direction, double kappa,
                                  double length_m, double bearing_rad) const noexcept {
  FieldCheck out;
  out.length_m = direction == 0.0 ? 0.0 : length_m;
  const double r = params_.robot_radius_m;
  const double c = std::cos(bearing_rad);
  const double s = std::sin(bearing_rad);
  const bool arc = std::abs(kappa) * out.length_m > kStraightTurn;
  const double rho = arc ? 1.0 / std::abs(kappa) : 0.0;
  const double phi_max = arc ? std::min(out.length_m / rho, 2.0 * std::numbers::pi) : 0.0;
  for (const core::Vec2& p0 : points) {
    if (!std::isfinite(p0.x) || !std::isfinite(p0.y)) continue;
    // Into the frame of the sweep: heading along the bearing, travel along
    // +x (mirrored for reverse), turning left (mirrored for a right turn).
    core::Vec2 p{c * p0.x + s * p0.y, -s * p0.x + c * p0.y};
    if (direction < 0.0) p.x = -p.x;
    if (kappa < 0.0) p.y = -p.y;
    double d = 0.0;
    if (out.length_m == 0.0) {
      d = std::hypot(p.x, p.y);
    } else if (arc) {
      d = to_left_arc(p, rho, phi_max);
    } else {
      d = to_segment(p, out.length_m);
    }
    const double range = std::hypot(p0.x, p0.y);
    if (d >= std::min(r, range - kApproach)) continue;
    if (out.offending == 0 || range < out.nearest_range_m) {
      out.nearest = p0;
      out.nearest_range_m = range;
    }
    ++out.offending;
  }
  out.blocked = out.offending > 0;
  return out;
}

std::size_t to_robot_frame(const core::Scan& scan, const core::Pose2& mount, std::span<core::Vec2> out) noexcept {
  std::size_t n = 0;
  const std::size_t beams = std::min<std::size_t>(scan.count, core::Scan::capacity());
  for (std::size_t i = 0; i < beams && n < out.size(); ++i) {
    if (!scan.valid(i)) continue;
    const double b = scan.bearing(i);
    const double range = static_cast<double>(scan.range[i]);
    out[n++] = mount.apply(core::Vec2{range * std::cos(b), range * std::sin(b)});
  }
  return n;
}

}  // namespace nbvscout::safety
