// ProtectiveField on tiny hand-made scans: returns just inside and just
// outside the swept disc, straight and on an arc, forward and reverse,
// rotation in place, a return behind the robot while driving forward, a
// return already inside the disc, and the release test of a new command.
#include "onboard/safety/protective_field.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <numbers>
#include <vector>

namespace {

using nbvscout::base::Twist2D;
using nbvscout::core::Vec2;
using nbvscout::safety::FieldCheck;
using nbvscout::safety::ProtectiveField;
using nbvscout::safety::ProtectiveFieldParams;

constexpr double kRadius = 0.25;
constexpr double kDecel = 1.0;
constexpr double kMargin = 0.05;
constexpr double kLatency = 0.05;

ProtectiveField field() {
  ProtectiveField f;
  EXPECT_EQ(f.configure(ProtectiveFieldParams{kRadius, kDecel, kMargin}), ProtectiveField::ConfigResult::kOk);
  return f;
}

// L at 0.3 m/s: 0.045 + 0.015 + 0.05 = 0.11 m.
constexpr double kL = 0.3 * 0.3 / (2.0 * kDecel) + 0.3 * kLatency + kMargin;

FieldCheck at(const ProtectiveField& f, std::vector<Vec2> pts, Twist2D cmd, Twist2D meas) {
  return f.check(pts, cmd, meas, kLatency);
}

TEST(ProtectiveFieldTest, SweepLengthIsStoppingDistancePlusLatencyPlusMargin) {
  const ProtectiveField f = field();
  EXPECT_NEAR(f.sweep_length(0.3, kLatency), 0.11, 1e-12);
  EXPECT_NEAR(f.sweep_length(-0.3, kLatency), 0.11, 1e-12);
  EXPECT_NEAR(f.sweep_length(0.0, kLatency), 0.0, 1e-12);
  EXPECT_NEAR(f.sweep_length(0.5, 0.0), 0.125 + kMargin, 1e-12);
}

TEST(ProtectiveFieldTest, ReturnJustInsideAndJustOutsideTheStraightSweep) {
  const ProtectiveField f = field();
  const Twist2D v{0.3, 0.0};
  const double front = kL + kRadius;  // the field's tip, on the heading
  const FieldCheck in = at(f, {{front - 0.005, 0.0}}, v, v);
  EXPECT_TRUE(in.blocked);
  EXPECT_EQ(in.offending, 1U);
  EXPECT_NEAR(in.nearest.x, front - 0.005, 1e-12);
  EXPECT_NEAR(in.nearest_range_m, front - 0.005, 1e-12);
  EXPECT_NEAR(in.length_m, kL, 1e-12);
  EXPECT_FALSE(at(f, {{front + 0.005, 0.0}}, v, v).blocked);
  // Beside the sweep: the disc's side at mid-length.
  EXPECT_TRUE(at(f, {{kL / 2.0, kRadius - 0.005}}, v, v).blocked);
  EXPECT_FALSE(at(f, {{kL / 2.0, -(kRadius + 0.005)}}, v, v).blocked);
  // The rounded corner of the tip: 45 deg off the end point.
  const double k = std::sqrt(0.5);
  EXPECT_TRUE(at(f, {{kL + k * (kRadius - 0.005), k * (kRadius - 0.005)}}, v, v).blocked);
  EXPECT_FALSE(at(f, {{kL + k * (kRadius + 0.005), k * (kRadius + 0.005)}}, v, v).blocked);
}

TEST(ProtectiveFieldTest, NearestOfSeveralOffendingReturnsIsReported) {
  const ProtectiveField f = field();
  const Twist2D v{0.3, 0.0};
  const FieldCheck c = at(f, {{0.34, 0.02}, {2.0, 0.0}, {0.30, -0.01}, {0.33, 0.0}}, v, v);
  EXPECT_TRUE(c.blocked);
  EXPECT_EQ(c.offending, 3U);
  EXPECT_NEAR(c.nearest.x, 0.30, 1e-12);
  EXPECT_NEAR(c.nearest.y, -0.01, 1e-12);
  EXPECT_NEAR(c.nearest_range_m, std::hypot(0.30, 0.01), 1e-12);
}

TEST(ProtectiveFieldTest, ArcSweepFollowsTheCommandedCurvature) {
  // A left arc of radius 0.2 m at 0.3 m/s: v = 0.3, w = 1.5; L = 0.11 m
  // is 0.55 rad of the circle about (0, 0.2).
  const ProtectiveField f = field();
  const Twist2D cmd{0.3, 1.5};
  const double rho = 0.2;
  const double phi = kL / rho;
  const Vec2 end{rho * std::sin(phi), rho - rho * std::cos(phi)};
  const Vec2 heading{std::cos(phi), std::sin(phi)};  // the tangent at the end
  const Vec2 tip_in{end.x + (kRadius - 0.005) * heading.x, end.y + (kRadius - 0.005) * heading.y};
  const Vec2 tip_out{end.x + (kRadius + 0.005) * heading.x, end.y + (kRadius + 0.005) * heading.y};
  EXPECT_TRUE(at(f, {tip_in}, cmd, cmd).blocked);
  EXPECT_FALSE(at(f, {tip_out}, cmd, cmd).blocked);
  // Straight ahead at the straight sweep's tip less 1 cm: the arc turns away from it.
  EXPECT_TRUE(at(f, {{kL + kRadius - 0.01, 0.0}}, Twist2D{0.3, 0.0}, Twist2D{0.3, 0.0}).blocked);
  EXPECT_FALSE(at(f, {{kL + kRadius - 0.01, -0.08}}, cmd, cmd).blocked);
  // A right arc is the mirror image.
  const Twist2D right{0.3, -1.5};
  EXPECT_TRUE(at(f, {{tip_in.x, -tip_in.y}}, right, right).blocked);
  EXPECT_FALSE(at(f, {{tip_out.x, -tip_out.y}}, right, right).blocked);
}

TEST(ProtectiveFieldTest, ReverseMotionSweepsBehind) {
  const ProtectiveField f = field();
  const Twist2D back{-0.3, 0.0};
  const double tip = kL + kRadius;
  EXPECT_TRUE(at(f, {{-(tip - 0.005), 0.0}}, back, back).blocked);
  EXPECT_FALSE(at(f, {{-(tip + 0.005), 0.0}}, back, back).blocked);
  // Ahead of the robot, beyond the disc: not in a reverse field.
  EXPECT_FALSE(at(f, {{kRadius + 0.01, 0.0}}, back, back).blocked);
  // Reverse on an arc: v < 0, w > 0 swings the rear to the right (kappa =
  // w / v < 0): the forward left arc's tip, mirrored x -> -x and y -> -y.
  const Twist2D arc{-0.3, 1.5};
  const double rho = 0.2;
  const double phi = kL / rho;
  const Vec2 end{rho * std::sin(phi), rho - rho * std::cos(phi)};
  const Vec2 heading{std::cos(phi), std::sin(phi)};
  const Vec2 tip_in{-(end.x + (kRadius - 0.005) * heading.x), -(end.y + (kRadius - 0.005) * heading.y)};
  const Vec2 tip_out{-(end.x + (kRadius + 0.005) * heading.x), -(end.y + (kRadius + 0.005) * heading.y)};
  EXPECT_TRUE(at(f, {tip_in}, arc, arc).blocked);
  EXPECT_FALSE(at(f, {tip_out}, arc, arc).blocked);
  EXPECT_FALSE(at(f, {{tip_in.x, -tip_in.y}}, arc, arc).blocked) << "the rear swings right, not left";
}

TEST(ProtectiveFieldTest, RotationInPlaceSweepsOnlyTheDisc) {
  const ProtectiveField f = field();
  const Twist2D spin{0.0, 1.0};
  EXPECT_FALSE(at(f, {{kRadius + 0.005, 0.0}, {0.0, kRadius + 0.005}, {-kRadius - 0.005, 0.0}}, spin, spin).blocked);
  // A return inside the disc: turning on the centre brings it no nearer.
  const FieldCheck in = at(f, {{kRadius - 0.005, 0.0}}, spin, spin);
  EXPECT_FALSE(in.blocked);
  EXPECT_NEAR(in.length_m, 0.0, 1e-12);
  // Standing still: the same disc.
  EXPECT_FALSE(at(f, {{kRadius + 0.005, 0.0}}, Twist2D{}, Twist2D{}).blocked);
}

TEST(ProtectiveFieldTest, ReturnBehindTheRobotWhileDrivingForwardIsClear) {
  const ProtectiveField f = field();
  const Twist2D v{0.3, 0.0};
  EXPECT_FALSE(at(f, {{-(kRadius + 0.005), 0.0}, {-0.3, 0.1}, {-1.0, 0.0}}, v, v).blocked);
  EXPECT_FALSE(at(f, {{-(kRadius - 0.005), 0.0}}, v, v).blocked) << "inside the disc, but left behind";
}

TEST(ProtectiveFieldTest, AReturnInsideTheDiscBlocksOnlyTheMotionsThatApproachIt) {
  const ProtectiveField f = field();
  // 0.18 m from the centre, ahead and to the left.
  const std::vector<Vec2> wedged{{0.1, 0.15}};
  EXPECT_TRUE(at(f, wedged, Twist2D{0.3, 0.0}, Twist2D{0.3, 0.0}).blocked);
  EXPECT_TRUE(at(f, wedged, Twist2D{0.3, -1.0}, Twist2D{0.3, -1.0}).blocked) << "a right turn still starts toward it";
  EXPECT_FALSE(at(f, wedged, Twist2D{-0.3, 0.0}, Twist2D{-0.3, 0.0}).blocked);
  EXPECT_FALSE(at(f, wedged, Twist2D{0.0, 1.0}, Twist2D{0.0, 1.0}).blocked);
  EXPECT_TRUE(f.check_straight(wedged, std::numbers::pi / 2.0, 0.3).blocked);
  EXPECT_FALSE(f.check_straight(wedged, -std::numbers::pi / 2.0, 0.3).blocked);
  // Sideways past it, at right angles to the line to it: the distance never shrinks.
  EXPECT_FALSE(f.check_straight(std::vector<Vec2>{{0.0, 0.15}}, 0.0, 0.3).blocked);
  // Away from it, but toward another return beyond the disc: that one blocks.
  const FieldCheck both = f.check_straight(std::vector<Vec2>{{0.1, 0.15}, {-0.4, 0.0}}, std::numbers::pi, 0.3);
  EXPECT_TRUE(both.blocked);
  EXPECT_EQ(both.offending, 1U);
  EXPECT_NEAR(both.nearest.x, -0.4, 1e-12);
}

TEST(ProtectiveFieldTest, SpeedIsTheLargerOfCommandedAndMeasured) {
  const ProtectiveField f = field();
  // Accelerating: commanded 0.3, still at 0.1: the field is 0.3's.
  const double tip = kL + kRadius;
  EXPECT_TRUE(at(f, {{tip - 0.005, 0.0}}, Twist2D{0.3, 0.0}, Twist2D{0.1, 0.0}).blocked);
  // Braking (command zero, still rolling forward at 0.3): the same field, from the measurement.
  EXPECT_TRUE(at(f, {{tip - 0.005, 0.0}}, Twist2D{}, Twist2D{0.3, 0.0}).blocked);
  EXPECT_FALSE(at(f, {{tip + 0.005, 0.0}}, Twist2D{}, Twist2D{0.3, 0.0}).blocked);
}

TEST(ProtectiveFieldTest, StraightCheckAlongABearing) {
  const ProtectiveField f = field();
  // A first segment to the left (bearing +90 deg), 0.5 m long.
  EXPECT_TRUE(f.check_straight(std::vector<Vec2>{{0.0, 0.7}}, std::numbers::pi / 2.0, 0.5).blocked);
  EXPECT_FALSE(f.check_straight(std::vector<Vec2>{{0.0, 0.76}}, std::numbers::pi / 2.0, 0.5).blocked);
  EXPECT_FALSE(f.check_straight(std::vector<Vec2>{{0.7, 0.0}}, std::numbers::pi / 2.0, 0.5).blocked);
  EXPECT_FALSE(f.check_straight(std::vector<Vec2>{}, 0.0, 0.5).blocked);
}

TEST(ProtectiveFieldTest, ReleaseChecksTheFirstWaypointTheFollowerDrivesTo) {
  const ProtectiveField f = field();
  // The robot at (1, 1) facing +y (odometry frame); a wall return 0.4 m
  // ahead of it (robot frame x 0.4) and one 0.3 m to its right (y -0.3).
  const nbvscout::core::Pose2 pose{1.0, 1.0, std::numbers::pi / 2.0};
  const std::vector<Vec2> ahead{{0.4, 0.0}};
  const std::vector<Vec2> right{{0.0, -0.3}};
  // The first waypoint (1, 1.05) is within the 0.1 m tolerance: skipped; the
  // next (2, 1) lies to the robot's right, 1 m away: L at 0.3 m/s = 0.11 m.
  const std::vector<nbvscout::base::Waypoint> path{{1.0, 1.05}, {2.0, 1.0}};
  EXPECT_FALSE(f.check_release(ahead, path, pose, 0.1, 0.3, kLatency).blocked);
  const FieldCheck r = f.check_release(right, path, pose, 0.1, 0.3, kLatency);
  EXPECT_TRUE(r.blocked);
  EXPECT_NEAR(r.length_m, kL, 1e-12);
  // A waypoint nearer than L minus the margin: the sweep is its distance plus the margin.
  const std::vector<nbvscout::base::Waypoint> near{{1.0, 1.04}};
  EXPECT_NEAR(f.check_release(ahead, near, pose, 0.02, 0.3, kLatency).length_m, 0.04 + kMargin, 1e-9);
  // No path (a rotation in place) or only waypoints within tolerance: the disc alone.
  EXPECT_FALSE(f.check_release(ahead, {}, pose, 0.1, 0.3, kLatency).blocked);
  EXPECT_FALSE(f.check_release(std::vector<Vec2>{{0.2, 0.0}}, {}, pose, 0.1, 0.3, kLatency).blocked);
  // Wedged by a return inside the disc: a path that leaves it behind is released, one into it is not.
  const std::vector<Vec2> wedged{{0.0, 0.2}};  // 0.2 m to the robot's left, i.e. toward -x in odometry
  EXPECT_FALSE(f.check_release(wedged, std::vector<nbvscout::base::Waypoint>{{2.0, 1.0}}, pose, 0.1, 0.3, kLatency)
                   .blocked);
  EXPECT_TRUE(f.check_release(wedged, std::vector<nbvscout::base::Waypoint>{{0.0, 1.0}}, pose, 0.1, 0.3, kLatency)
                  .blocked);
  const std::vector<nbvscout::base::Waypoint> here{{1.02, 1.0}};
  EXPECT_NEAR(f.check_release(ahead, here, pose, 0.1, 0.3, kLatency).length_m, 0.0, 1e-12);
}

TEST(ProtectiveFieldTest, ScanToRobotFrameAppliesTheMount) {
  nbvscout::core::Scan scan;
  scan.angle_min = static_cast<float>(-std::numbers::pi / 2.0);
  scan.angle_increment = static_cast<float>(std::numbers::pi / 2.0);
  scan.count = 3;
  scan.range = {};
  scan.range[0] = 1.0F;
  scan.range[1] = std::nanf("");
  scan.range[2] = 2.0F;
  std::array<Vec2, 4> out{};
  const std::size_t n = nbvscout::safety::to_robot_frame(scan, nbvscout::core::Pose2{0.1, 0.0, 0.0}, out);
  ASSERT_EQ(n, 2U);
  EXPECT_NEAR(out[0].x, 0.1, 1e-6);
  EXPECT_NEAR(out[0].y, -1.0, 1e-6);
  EXPECT_NEAR(out[1].x, 0.1, 1e-6);
  EXPECT_NEAR(out[1].y, 2.0, 1e-6);
}

TEST(ProtectiveFieldTest, ConfigureRejectsBadParameters) {
  ProtectiveField f;
  EXPECT_EQ(f.configure({0.0, 1.0, 0.05}), ProtectiveField::ConfigResult::kBadRadius);
  EXPECT_EQ(f.configure({0.25, 0.0, 0.05}), ProtectiveField::ConfigResult::kBadDeceleration);
  EXPECT_EQ(f.configure({0.25, 1.0, -0.01}), ProtectiveField::ConfigResult::kBadMargin);
}

}  // namespace
