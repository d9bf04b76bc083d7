// Command clamping: whatever the base sends, the robot only ever acts on a
// command brought inside its configured limits.
//
// Speeds: every waypoint speed is capped at max_speed, every turn rate at
// max_turn_rate. Accelerations: a path is a chain of segments (current
// position -> waypoint 1 -> ... -> waypoint n) with a cruise speed each; the
// robot changes speed at the waypoints with |a| <= max_accel and stops at
// the last one. So s_1^2 <= v0^2 + 2 a d_1, s_{i+1}^2 <= s_i^2 + 2 a d_{i+1}
// (speeding up on the next segment), s_i^2 <= s_{i+1}^2 + 2 a d_i (slowing
// down on this one) and s_n^2 <= 2 a d_n. A forward pass enforces the first
// two and a backward pass the last two; lowering a speed in the backward
// pass never breaks a forward constraint, so the result meets all four (the
// usual time-optimal speed-profile argument). A rotation by theta starting
// and ending at rest reaches at most sqrt(|theta| alpha_max), so its rate is
// capped there too (90 deg for each step of a 360 deg view).
//
// Commands that cannot be made safe by lowering a value are rejected: NaN or
// infinite values, negative speeds, a zero turn rate, rotations beyond
// max_rotate_angle, a speed mode other than 1/5/30 scans/s, a batch or an
// averaging count of 0. Sensor settings above their limits are clamped.
//
// No memory; clamp_command is O(waypoints), in place.
#pragma once

#include <cstdint>
#include <string_view>

#include "core/pose2.hpp"
#include "offboard_link/command.hpp"
#include "offboard_link/link_types.hpp"

namespace nbvscout::link {

struct CommandLimits {
  double max_speed_m_s = 0.3;
  double max_accel_m_s2 = 0.3;
  double max_turn_rate_rad_s = 0.8;
  double max_turn_accel_rad_s2 = 1.0;
  double max_rotate_angle_rad = 6.283185307179586;
  std::uint16_t max_batch = 100;
  std::uint8_t max_averaging = 250;  // the LMS mean mode takes 2..250
};

enum class [[nodiscard]] LimitsError : std::uint8_t {
  kOk, kSpeed, kAccel, kTurnRate, kTurnAccel, kRotateAngle, kBatch, kAveraging,
};
[[nodiscard]] LimitsError validate(const CommandLimits& limits) noexcept;
[[nodiscard]] std::string_view describe(LimitsError e) noexcept;

// What the robot knows of its own motion when the command arrives.
struct MotionState {
  core::Pose2 pose;              // odometry frame
  double speed_m_s = 0.0;  // along the heading
};

enum class ClampOutcome : std::uint8_t { kAccepted, kClamped, kRejected };

enum class RejectReason : std::uint8_t {
  kNone,
  kNotFinite,
  kNegativeSpeed,
  kEmptyPath,
  kZeroRate,
  kAngleBeyondLimit,
  kBadSpeedMode,
  kZeroCount,
  kUnknownKind,
};
[[nodiscard]] std::string_view describe(RejectReason r) noexcept;

struct [[nodiscard]] ClampResult {
  ClampOutcome outcome = ClampOutcome::kAccepted;
  RejectReason reason = RejectReason::kNone;
};

// Brings `command` inside `limits` (which passed validate()), in place.
// On kRejected the command must not be executed.
ClampResult clamp_command(Command& command, const CommandLimits& limits, const MotionState& current) noexcept;

}  // namespace nbvscout::link
