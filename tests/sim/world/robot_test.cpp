// The disc robot: exact unicycle integration, collisions found along each
// step's swept disc (head-on, on an arc, in a door too narrow), none when
// passing walls or doors with room to spare, refused placements and bad
// commands counted and survived.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "sim/world/diff_drive_robot.hpp"
#include "sim/world/robot_scan_source.hpp"
#include "tests/support/worlds.hpp"

namespace nbvscout::world {
namespace {

constexpr double kPi = std::numbers::pi;

TEST(DiffDrive, IntegratesArcsExactly) {
  const FloorPlan plan = test::room(0, 0, 20, 20);
  DiffDriveRobot robot(plan, 0.3);
  ASSERT_EQ(robot.place({5.0, 5.0, 0.0}), PlaceStatus::kOk);
  // 4 s at v = 0.5 m/s, omega = 0.25 rad/s: 1 rad along a circle of radius 2 m.
  for (int i = 0; i < 400; ++i) ASSERT_EQ(robot.step(0.5, 0.25, 0.01), MoveStatus::kMoved);
  EXPECT_NEAR(robot.pose().x, 5.0 + 2.0 * std::sin(1.0), 1e-9);
  EXPECT_NEAR(robot.pose().y, 5.0 + 2.0 * (1.0 - std::cos(1.0)), 1e-9);
  EXPECT_NEAR(robot.pose().theta, 1.0, 1e-9);
  EXPECT_NEAR(robot.odometer_m(), 2.0, 1e-9);
  // Turning in place moves nothing and drives no distance.
  ASSERT_EQ(robot.step(0.0, 1.0, 0.5), MoveStatus::kMoved);
  EXPECT_NEAR(robot.pose().theta, 1.5, 1e-12);
  EXPECT_NEAR(robot.odometer_m(), 2.0, 1e-12);
  // Straight back along the new heading in one long step.
  ASSERT_EQ(robot.step(-1.0, 0.0, 2.0), MoveStatus::kMoved);
  EXPECT_NEAR(robot.pose().x, 5.0 + 2.0 * std::sin(1.0) - 2.0 * std::cos(1.5), 1e-9);
  EXPECT_NEAR(robot.odometer_m(), 4.0, 1e-9);
  EXPECT_EQ(robot.collisions(), 0U);
  EXPECT_FALSE(robot.first_collision().has_value());
}

TEST(DiffDrive, StopsAtTheWallHeadOn) {
  const FloorPlan plan = test::room(0, 0, 10, 10);
  DiffDriveRobot robot(plan, 0.3);
  ASSERT_EQ(robot.place({2.005, 5.0, 0.0}), PlaceStatus::kOk);
  int moved = 0;
  for (int i = 0; i < 1000; ++i) {
    if (robot.step(1.0, 0.0, 0.01) == MoveStatus::kMoved) ++moved;
  }
  // The disc touches x = 10 when its centre reaches 9.7.
  ASSERT_TRUE(robot.first_collision().has_value());
  EXPECT_NEAR(robot.first_collision()->x, 9.7, 1e-4);
  EXPECT_NEAR(robot.first_collision()->y, 5.0, 1e-12);
  EXPECT_LE(robot.first_collision()->x, 9.7);
  EXPECT_EQ(moved, 769);  // whole 0.01 m steps up to x = 9.695
  EXPECT_EQ(robot.collisions(), static_cast<unsigned>(1000 - moved));
  EXPECT_NEAR(robot.pose().x, 9.7, 1e-4);
  EXPECT_NEAR(robot.odometer_m(), 7.695, 1e-4);
  // Backing away is free again.
  EXPECT_EQ(robot.step(-1.0, 0.0, 0.5), MoveStatus::kMoved);
  EXPECT_NEAR(robot.pose().x, 9.2, 1e-4);
}

TEST(DiffDrive, OneLongStepThroughAWallIsCaught) {
  // A 5 cm thick wall across the room: a single 10 m step must not tunnel.
  const std::vector<Ring> rings{test::box(0, 0, 10, 4), test::box(5.0, -1.0, 5.05, 5.0)};
  const FloorPlan plan = FloorPlan::from_rings(rings, "split");
  DiffDriveRobot robot(plan, 0.2);
  ASSERT_EQ(robot.place({1.0, 2.0, 0.0}), PlaceStatus::kOk);
  EXPECT_EQ(robot.step(10.0, 0.0, 1.0), MoveStatus::kCollision);
  EXPECT_NEAR(robot.pose().x, 4.8, 1e-2);
  EXPECT_LE(robot.pose().x, 4.8);
}

TEST(DiffDrive, ArcIntoAWall) {
  const FloorPlan plan = test::room(0, 0, 10, 10);
  // A circle of radius 3 about (5, 5) keeps the 0.25 m disc inside: free.
  DiffDriveRobot robot(plan, 0.25);
  ASSERT_EQ(robot.place({5.0, 2.0, 0.0}), PlaceStatus::kOk);
  for (int i = 0; i < 2000; ++i) ASSERT_EQ(robot.step(0.3, 0.1, 0.1), MoveStatus::kMoved) << i;
  EXPECT_EQ(robot.collisions(), 0U);
  // A circle of radius 5 about (5, 6) from (5, 1): the centre reaches
  // x = 9.75 (the disc touches x = 10) at angle asin(0.95) along it.
  DiffDriveRobot wide(plan, 0.25);
  ASSERT_EQ(wide.place({5.0, 1.0, 0.0}), PlaceStatus::kOk);
  MoveStatus last = MoveStatus::kMoved;
  for (int i = 0; i < 2000 && last == MoveStatus::kMoved; ++i) last = wide.step(0.5, 0.1, 0.1);
  ASSERT_EQ(last, MoveStatus::kCollision);
  ASSERT_TRUE(wide.first_collision().has_value());
  const double phi = std::asin(0.95);
  EXPECT_NEAR(wide.first_collision()->x, 9.75, 1e-3);
  EXPECT_NEAR(wide.first_collision()->y, 6.0 - 5.0 * std::cos(phi), 1e-2);
  EXPECT_NEAR(wide.first_collision()->theta, phi, 1e-2);
  EXPECT_NEAR(wide.odometer_m(), 5.0 * phi, 1e-2);
}

TEST(DiffDrive, PushingAndCreepingAgainstAWallIsOneContactUntilTheRobotLeavesIt) {
  const FloorPlan plan = test::room(0, 0, 10, 10);
  DiffDriveRobot robot(plan, 0.3);
  ASSERT_EQ(robot.place({9.0, 5.0, 0.0}), PlaceStatus::kOk);
  while (robot.step(0.3, 0.0, 0.01) == MoveStatus::kMoved) {
  }
  EXPECT_EQ(robot.contacts(), 1U);
  EXPECT_TRUE(robot.in_contact());
  // The bisection stops the disc short of the wall by less than a
  // micrometre: creeping steps shorter than that gap are free, but the robot
  // has not left the wall.
  const double gap_m = 9.7 - robot.pose().x;
  ASSERT_GT(gap_m, 0.0);
  ASSERT_LT(gap_m, 1e-6);
  ASSERT_EQ(robot.step(0.25 * gap_m / 1e-3, 0.0, 1e-3), MoveStatus::kMoved);
  EXPECT_TRUE(robot.in_contact());
  EXPECT_EQ(robot.step(0.3, 0.0, 0.01), MoveStatus::kCollision);
  EXPECT_EQ(robot.contacts(), 1U);
  EXPECT_EQ(robot.collisions(), 2U);
  // Backing off by less than the release clearance keeps the contact; by more, ends it.
  ASSERT_EQ(robot.step(-0.5 * DiffDriveRobot::kContactReleaseM, 0.0, 1.0), MoveStatus::kMoved);
  EXPECT_TRUE(robot.in_contact());
  ASSERT_EQ(robot.step(-DiffDriveRobot::kContactReleaseM, 0.0, 1.0), MoveStatus::kMoved);
  EXPECT_FALSE(robot.in_contact());
  while (robot.step(0.3, 0.0, 0.01) == MoveStatus::kMoved) {
  }
  EXPECT_EQ(robot.contacts(), 2U);
  EXPECT_NEAR(robot.pose().x, 9.7, 1e-4);
}

TEST(DiffDrive, DoorsWideEnoughAndTooNarrow) {
  // Door 1 m wide: a 0.3 m disc passes along its middle, a 0.55 m one cannot.
  const std::vector<Ring> rings{test::two_rooms(1.0, 2.0)};
  const FloorPlan plan = FloorPlan::from_rings(rings, "two rooms");
  DiffDriveRobot small(plan, 0.3);
  ASSERT_EQ(small.place({2.0, 1.5, 0.0}), PlaceStatus::kOk);
  for (int i = 0; i < 500; ++i) ASSERT_EQ(small.step(1.0, 0.0, 0.01), MoveStatus::kMoved);
  EXPECT_NEAR(small.pose().x, 7.0, 1e-9);
  DiffDriveRobot big(plan, 0.55);
  ASSERT_EQ(big.place({2.0, 1.5, 0.0}), PlaceStatus::kOk);
  MoveStatus s = MoveStatus::kMoved;
  while (s == MoveStatus::kMoved) s = big.step(1.0, 0.0, 0.01);
  EXPECT_EQ(s, MoveStatus::kCollision);
  // It touches the door's corners (4, 1) and (4, 2) at 4 - sqrt(0.55^2 - 0.5^2).
  EXPECT_NEAR(big.pose().x, 4.0 - std::sqrt(0.55 * 0.55 - 0.25), 1e-4);
  EXPECT_EQ(big.collisions(), 1U);
}

TEST(DiffDrive, PassingAlongAWallIsNoCollision) {
  const FloorPlan plan = test::room(0, 0, 10, 10);
  DiffDriveRobot robot(plan, 0.3);
  ASSERT_EQ(robot.place({1.0, 0.301, 0.0}), PlaceStatus::kOk);
  for (int i = 0; i < 800; ++i) ASSERT_EQ(robot.step(1.0, 0.0, 0.01), MoveStatus::kMoved);
  EXPECT_EQ(robot.collisions(), 0U);
}

TEST(DiffDrive, RefusedPlacementsAndBadCommands) {
  const std::vector<Ring> rings{test::box(0, 0, 10, 10), test::box(4, 4, 6, 6)};
  const FloorPlan plan = FloorPlan::from_rings(rings, "pillar");
  DiffDriveRobot robot(plan, 0.3);
  EXPECT_EQ(robot.step(1.0, 0.0, 0.1), MoveStatus::kBadCommand);  // not placed yet
  EXPECT_EQ(robot.place({5.0, 5.0, 0.0}), PlaceStatus::kNotFree);  // inside the pillar
  EXPECT_EQ(robot.place({12.0, 5.0, 0.0}), PlaceStatus::kNotFree);
  EXPECT_EQ(robot.place({0.2, 5.0, 0.0}), PlaceStatus::kTouchesWall);
  EXPECT_EQ(robot.place({3.8, 5.0, 0.0}), PlaceStatus::kTouchesWall);
  EXPECT_EQ(robot.place({std::nan(""), 5.0, 0.0}), PlaceStatus::kBadPose);
  ASSERT_EQ(robot.place({2.0, 2.0, 0.0}), PlaceStatus::kOk);
  EXPECT_EQ(robot.step(std::nan(""), 0.0, 0.1), MoveStatus::kBadCommand);
  EXPECT_EQ(robot.step(1.0, INFINITY, 0.1), MoveStatus::kBadCommand);
  EXPECT_EQ(robot.step(1.0, 0.0, 0.0), MoveStatus::kBadCommand);
  EXPECT_EQ(robot.step(1.0, 0.0, -0.1), MoveStatus::kBadCommand);
  EXPECT_EQ(robot.bad_commands(), 5U);
  EXPECT_NEAR(robot.pose().x, 2.0, 1e-12);
  EXPECT_EQ(robot.step(1.0, 0.0, 0.1), MoveStatus::kMoved);
  EXPECT_NEAR(robot.pose().x, 2.1, 1e-12);
}

TEST(RobotScanSource, ScansFromTheRobotsPoseThroughItsMount) {
  const FloorPlan plan = test::room(0, 0, 10, 10);
  DiffDriveRobot robot(plan, 0.3);
  ASSERT_EQ(robot.place({5.0, 5.0, kPi / 2}), PlaceStatus::kOk);
  LaserParams p;
  p.range_sigma_m = 0.0;
  SimulatedLaser laser(plan.index(), p);
  // Laser 0.2 m ahead of the centre, turned to face the robot's left.
  RobotScanSource source(robot, laser, {0.2, 0.0, kPi / 2});
  ScanSource& scan_source = source;
  std::vector<float> ranges(3);
  scan_source.scan(-kPi / 2, kPi / 2, ranges);
  // Sensor at (5, 5.2) facing -x: right is +y, ahead -x, left -y.
  EXPECT_NEAR(ranges[0], 4.8, 1e-5);
  EXPECT_NEAR(ranges[1], 5.0, 1e-5);
  EXPECT_NEAR(ranges[2], 5.2, 1e-5);
  ASSERT_EQ(robot.place({3.0, 5.0, kPi / 2}), PlaceStatus::kOk);
  scan_source.scan(-kPi / 2, kPi / 2, ranges);
  EXPECT_NEAR(ranges[1], 3.0, 1e-5);
}

}  // namespace
}  // namespace nbvscout::world
