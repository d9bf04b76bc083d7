// Command clamping against hand-computed speed and acceleration limits.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "offboard_link/command_clamp.hpp"

namespace nbvscout::link {
namespace {

CommandLimits limits() {
  CommandLimits l;
  l.max_speed_m_s = 0.5;
  l.max_accel_m_s2 = 0.25;
  l.max_turn_rate_rad_s = 1.0;
  l.max_turn_accel_rad_s2 = 2.0;
  l.max_rotate_angle_rad = 2.0 * std::numbers::pi;
  l.max_batch = 50;
  l.max_averaging = 100;
  return l;
}

Command path(std::initializer_list<Waypoint> wps) {
  Command c;
  c.kind = CommandKind::kWaypointPath;
  for (const Waypoint& w : wps) c.waypoints[c.waypoint_count++] = w;
  return c;
}

TEST(CommandClamp, LimitsValidate) {
  EXPECT_EQ(validate(limits()), LimitsError::kOk);
  CommandLimits l = limits();
  l.max_speed_m_s = std::nan("");
  EXPECT_EQ(validate(l), LimitsError::kSpeed);
  l = limits();
  l.max_turn_accel_rad_s2 = 0.0;
  EXPECT_EQ(validate(l), LimitsError::kTurnAccel);
}

TEST(CommandClamp, PathWithinLimitsIsAccepted) {
  // 10 m segments: 2 a d = 5 m^2/s^2, so 0.5 m/s is reachable and stoppable.
  Command c = path({{10.0, 0.0, 0.4}, {20.0, 0.0, 0.5}});
  const ClampResult r = clamp_command(c, limits(), MotionState{});
  EXPECT_EQ(r.outcome, ClampOutcome::kAccepted);
  EXPECT_DOUBLE_EQ(c.waypoints[0].speed_m_s, 0.4);
  EXPECT_DOUBLE_EQ(c.waypoints[1].speed_m_s, 0.5);
}

TEST(CommandClamp, SpeedBeyondTheLimitIsClamped) {
  Command c = path({{10.0, 0.0, 3.0}, {20.0, 0.0, 0.2}});
  const ClampResult r = clamp_command(c, limits(), MotionState{});
  EXPECT_EQ(r.outcome, ClampOutcome::kClamped);
  EXPECT_DOUBLE_EQ(c.waypoints[0].speed_m_s, 0.5);
  EXPECT_DOUBLE_EQ(c.waypoints[1].speed_m_s, 0.2);
}

TEST(CommandClamp, AccelerationBoundsTheSpeedProfile) {
  // From rest at the origin: segment 1 is 0.08 m long, so s1 <= sqrt(2 * 0.25 * 0.08) = 0.2.
  // Segment 2 is 0.1 m: speeding up, s2 <= sqrt(0.2^2 + 0.05) = 0.3; it is the last
  // segment, so also s2 <= sqrt(2 * 0.25 * 0.1) = 0.2236.
  Command c = path({{0.08, 0.0, 0.5}, {0.08, 0.1, 0.5}});
  const ClampResult r = clamp_command(c, limits(), MotionState{});
  EXPECT_EQ(r.outcome, ClampOutcome::kClamped);
  EXPECT_NEAR(c.waypoints[0].speed_m_s, 0.2, 1e-12);
  EXPECT_NEAR(c.waypoints[1].speed_m_s, std::sqrt(0.05), 1e-12);
}

TEST(CommandClamp, DecelerationBeforeASlowSegment) {
  // The robot must slow from s1 to s2 = 0.1 within segment 1, only 0.02 m long:
  // s1^2 <= 0.1^2 + 2 a d1 = 0.01 + 0.01, even though it is already at 0.5 m/s.
  Command c = path({{0.02, 0.0, 0.5}, {5.02, 0.0, 0.1}});
  const MotionState moving{core::Pose2{}, 0.5};  // already at full speed: forward pass allows 0.5
  const ClampResult r = clamp_command(c, limits(), moving);
  EXPECT_EQ(r.outcome, ClampOutcome::kClamped);
  EXPECT_NEAR(c.waypoints[0].speed_m_s, std::sqrt(0.02), 1e-12);
  EXPECT_NEAR(c.waypoints[1].speed_m_s, 0.1, 1e-12);
  // Every constraint of the model holds afterwards.
  const double a2 = 2.0 * limits().max_accel_m_s2;
  const double s1 = c.waypoints[0].speed_m_s;
  const double s2 = c.waypoints[1].speed_m_s;
  EXPECT_LE(s1 * s1, 0.5 * 0.5 + a2 * 0.02 + 1e-12);
  EXPECT_LE(s2 * s2, s1 * s1 + a2 * 5.0 + 1e-12);
  EXPECT_LE(s1 * s1, s2 * s2 + a2 * 0.02 + 1e-12);
  EXPECT_LE(s2 * s2, a2 * 5.0 + 1e-12);
}

TEST(CommandClamp, BadPathsAreRejected) {
  Command c = path({{1.0, 0.0, -0.1}});
  EXPECT_EQ(clamp_command(c, limits(), MotionState{}).reason, RejectReason::kNegativeSpeed);
  c = path({{std::nan(""), 0.0, 0.1}});
  EXPECT_EQ(clamp_command(c, limits(), MotionState{}).reason, RejectReason::kNotFinite);
  c = path({});
  EXPECT_EQ(clamp_command(c, limits(), MotionState{}).outcome, ClampOutcome::kRejected);
}

TEST(CommandClamp, RotationRateCappedBySpeedAndAccelerationLimits) {
  Command c;
  c.kind = CommandKind::kRotate;
  c.angle_rad = std::numbers::pi;
  c.rate_rad_s = 5.0;
  EXPECT_EQ(clamp_command(c, limits(), MotionState{}).outcome, ClampOutcome::kClamped);
  EXPECT_DOUBLE_EQ(c.rate_rad_s, 1.0);
  // 0.1 rad from rest to rest reaches at most sqrt(0.1 * 2.0) = 0.447 rad/s.
  c.angle_rad = -0.1;
  c.rate_rad_s = 0.9;
  EXPECT_EQ(clamp_command(c, limits(), MotionState{}).outcome, ClampOutcome::kClamped);
  EXPECT_NEAR(c.rate_rad_s, std::sqrt(0.2), 1e-12);
  c.angle_rad = 7.0;
  EXPECT_EQ(clamp_command(c, limits(), MotionState{}).reason, RejectReason::kAngleBeyondLimit);
  c.angle_rad = 1.0;
  c.rate_rad_s = 0.0;
  EXPECT_EQ(clamp_command(c, limits(), MotionState{}).reason, RejectReason::kZeroRate);
}

TEST(CommandClamp, View360AndSensorSettings) {
  Command c;
  c.kind = CommandKind::kView360;
  c.rate_rad_s = 3.0;
  EXPECT_EQ(clamp_command(c, limits(), MotionState{}).outcome, ClampOutcome::kClamped);
  EXPECT_DOUBLE_EQ(c.rate_rad_s, 1.0);  // sqrt(pi/2 * 2) = 1.77 > 1.0: the rate limit binds

  c = Command{};
  c.kind = CommandKind::kSetSpeedMode;
  c.scans_per_s = 30;
  EXPECT_EQ(clamp_command(c, limits(), MotionState{}).outcome, ClampOutcome::kAccepted);
  c.scans_per_s = 10;
  EXPECT_EQ(clamp_command(c, limits(), MotionState{}).reason, RejectReason::kBadSpeedMode);

  c = Command{};
  c.kind = CommandKind::kSetBatch;
  c.batch = 500;
  EXPECT_EQ(clamp_command(c, limits(), MotionState{}).outcome, ClampOutcome::kClamped);
  EXPECT_EQ(c.batch, 50);
  c.batch = 0;
  EXPECT_EQ(clamp_command(c, limits(), MotionState{}).reason, RejectReason::kZeroCount);

  c = Command{};
  c.kind = CommandKind::kSetAveraging;
  c.averaging = 200;
  EXPECT_EQ(clamp_command(c, limits(), MotionState{}).outcome, ClampOutcome::kClamped);
  EXPECT_EQ(c.averaging, 100);

  c = Command{};
  c.kind = static_cast<CommandKind>(42);
  EXPECT_EQ(clamp_command(c, limits(), MotionState{}).reason, RejectReason::kUnknownKind);
}

}  // namespace
}  // namespace nbvscout::link
