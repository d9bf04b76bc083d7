// RobotBody: wheel travel moves the world's robot as a differential drive
// does, and a wall stops it and is one collision event.
#include "sim/hil/robot_body.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "sim/world/diff_drive_robot.hpp"
#include "tests/support/worlds.hpp"

namespace nbvscout::hil {
namespace {

constexpr double kTrack = 0.4;
constexpr double kDt = 0.001;

class RobotBodyTest : public ::testing::Test {
 protected:
  RobotBodyTest() : plan_(world::test::room(0, 0, 6, 4)), robot_(plan_, 0.25), body_(robot_, kTrack) {}

  // `seconds` of 1 ms steps with the wheels' surface speeds (m/s).
  void drive(double left_mps, double right_mps, double seconds) {
    const int steps = static_cast<int>(std::lround(seconds / kDt));
    for (int i = 0; i < steps; ++i) body_.on_wheel_travel(left_mps * kDt, right_mps * kDt, kDt);
  }

  world::FloorPlan plan_;
  world::DiffDriveRobot robot_;
  RobotBody body_;
};

TEST_F(RobotBodyTest, EqualWheelsDriveStraight) {
  ASSERT_EQ(robot_.place({1.0, 2.0, 0.0}), world::PlaceStatus::kOk);
  drive(0.4, 0.4, 2.5);
  EXPECT_NEAR(robot_.pose().x, 2.0, 1e-9);
  EXPECT_NEAR(robot_.pose().y, 2.0, 1e-12);
  EXPECT_NEAR(robot_.pose().theta, 0.0, 1e-12);
  EXPECT_NEAR(body_.v(), 0.4, 1e-9);
  EXPECT_NEAR(body_.omega(), 0.0, 1e-12);
  EXPECT_NEAR(robot_.odometer_m(), 1.0, 1e-9);
  EXPECT_EQ(body_.collisions(), 0U);
}

TEST_F(RobotBodyTest, OppositeWheelsTurnInPlace) {
  ASSERT_EQ(robot_.place({3.0, 2.0, 0.0}), world::PlaceStatus::kOk);
  drive(-0.1, 0.1, 2.0);  // omega = 0.2 / 0.4 = 0.5 rad/s
  EXPECT_NEAR(robot_.pose().theta, 1.0, 1e-9);
  EXPECT_NEAR(robot_.pose().x, 3.0, 1e-12);
  EXPECT_NEAR(robot_.pose().y, 2.0, 1e-12);
  EXPECT_NEAR(body_.omega(), 0.5, 1e-9);
}

TEST_F(RobotBodyTest, UnequalWheelsDriveAnArc) {
  ASSERT_EQ(robot_.place({1.0, 1.0, 0.0}), world::PlaceStatus::kOk);
  drive(0.3, 0.5, 2.0);  // v = 0.4 m/s, omega = 0.5 rad/s: radius 0.8 m, 1 rad
  EXPECT_NEAR(robot_.pose().x, 1.0 + 0.8 * std::sin(1.0), 1e-9);
  EXPECT_NEAR(robot_.pose().y, 1.0 + 0.8 * (1.0 - std::cos(1.0)), 1e-9);
  EXPECT_NEAR(robot_.pose().theta, 1.0, 1e-9);
}

TEST_F(RobotBodyTest, AWallStopsTheRobotAndIsOneCollision) {
  ASSERT_EQ(robot_.place({5.0, 2.0, 0.0}), world::PlaceStatus::kOk);
  drive(0.5, 0.5, 3.0);  // the wall x = 6 is 0.75 m from the disc
  EXPECT_NEAR(robot_.pose().x, 6.0 - 0.25, 1e-3);
  EXPECT_LE(robot_.pose().x, 6.0 - 0.25);
  EXPECT_EQ(body_.collisions(), 1U);
  EXPECT_TRUE(body_.in_contact());
  EXPECT_EQ(body_.v(), 0.0);
  EXPECT_TRUE(body_.take_new_collision());
  EXPECT_FALSE(body_.take_new_collision());
  // Backing off frees it; driving on is a second collision.
  drive(-0.2, -0.2, 0.5);
  EXPECT_FALSE(body_.in_contact());
  EXPECT_NEAR(robot_.pose().x, 5.75 - 0.1, 2e-3);
  drive(0.5, 0.5, 1.0);
  EXPECT_EQ(body_.collisions(), 2U);
  EXPECT_TRUE(body_.take_new_collision());
  EXPECT_EQ(body_.bad_steps(), 0U);
}

TEST_F(RobotBodyTest, DrivesRampingUpAgainstTheWallStayOneCollision) {
  // A re-enabled drive ramps up from rest: its first steps travel less than
  // the gap the contact left, and are free, without the robot leaving the wall.
  ASSERT_EQ(robot_.place({5.0001234, 2.0, 0.0}), world::PlaceStatus::kOk);
  drive(0.5, 0.5, 3.0);
  ASSERT_TRUE(body_.take_new_collision());
  ASSERT_GT(5.75 - robot_.pose().x, 1e-9);  // the contact left a gap
  for (int fault = 0; fault < 5; ++fault) {
    for (int i = 1; i <= 100; ++i) {
      const double travel_m = 1e-9 * i * i;  // 1 nm to 10 um per 1 ms step, growing from rest
      body_.on_wheel_travel(travel_m, travel_m, kDt);
    }
    body_.on_wheel_travel(0.0, 0.0, kDt);  // faulted again: the wheels stand
  }
  EXPECT_EQ(body_.collisions(), 1U);
  EXPECT_FALSE(body_.take_new_collision());
  EXPECT_TRUE(body_.in_contact());
  EXPECT_LE(robot_.pose().x, 6.0 - 0.25);
}

TEST_F(RobotBodyTest, StandingWheelsMoveNothing) {
  ASSERT_EQ(robot_.place({2.0, 2.0, 0.5}), world::PlaceStatus::kOk);
  drive(0.0, 0.0, 1.0);
  EXPECT_EQ(robot_.pose().x, 2.0);
  EXPECT_EQ(robot_.pose().theta, 0.5);
  EXPECT_EQ(body_.v(), 0.0);
}

TEST_F(RobotBodyTest, AnUnplacedRobotCountsBadSteps) {
  drive(0.1, 0.1, 0.01);
  EXPECT_EQ(body_.bad_steps(), 10U);
  EXPECT_EQ(body_.collisions(), 0U);
}

}  // namespace
}  // namespace nbvscout::hil
