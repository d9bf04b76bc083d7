// The base controller driving the emulated drives in simulated time, the
// drives' wheel travel moving the world's robot (RobotBody through the
// DriveEmulator's WheelTravelSink): the world's pose follows the commands,
// the motion time scale speeds it up, and a wall stops the world's robot
// where the drives' own dead reckoning would drive on.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>
#include <vector>

#include "sim/hil/robot_body.hpp"
#include "sim/world/diff_drive_robot.hpp"
#include "tests/support/sim_harness.hpp"
#include "tests/support/worlds.hpp"

namespace nbvscout::hil {
namespace {

using base::BaseState;

class Coupled {
 public:
  Coupled(double time_scale, core::Pose2 start, double slip_left = 0.0)
      : plan_(world::test::room(0, 0, 6, 4)),
        robot_(plan_, 0.25),
        body_(robot_, base::BaseConfig{}.track_width_m),
        harness_(base::BaseConfig{}, options(time_scale, slip_left)) {
    EXPECT_EQ(robot_.place(start), world::PlaceStatus::kOk);
    harness_.emulator().set_wheel_travel_sink(&body_);
    harness_.start();
    harness_.run(2.0, {}, [&] { return harness_.status().state == BaseState::kReady; });
    EXPECT_EQ(harness_.status().state, BaseState::kReady);
  }
  test::SimHarness& h() { return harness_; }
  const world::DiffDriveRobot& robot() const { return robot_; }
  const RobotBody& body() const { return body_; }

 private:
  static drive_emulator::DriveEmulatorOptions options(double time_scale, double slip_left) {
    drive_emulator::DriveEmulatorOptions o;
    o.time_scale = time_scale;
    o.slip_left = slip_left;
    return o;
  }
  world::FloorPlan plan_;
  world::DiffDriveRobot robot_;
  RobotBody body_;
  test::SimHarness harness_;
};

TEST(DriveCoupling, APathCommandMovesTheWorldsRobotThere) {
  Coupled c(1.0, {1.0, 1.0, 0.0});
  const std::vector<base::Waypoint> path{{1.5, 0.0}, {1.5, 1.0}};
  ASSERT_EQ(c.h().controller().command_path(path, std::numbers::pi, c.h().now()),
            base::BaseController::CommandResult::kAccepted);
  c.h().run(
      30.0, [&] { c.h().controller().keep_alive(c.h().now()); },
      [&] { return c.h().status().state == BaseState::kReady && !c.h().controller().follower().active(); });
  c.h().run(0.5);
  // Odometry starts at (0, 0, 0); the world's robot at (1, 1, 0).
  EXPECT_NEAR(c.robot().pose().x, 2.5, 0.02);
  EXPECT_NEAR(c.robot().pose().y, 2.0, 0.02);
  EXPECT_NEAR(std::remainder(c.robot().pose().theta - std::numbers::pi, 2 * std::numbers::pi), 0.0, 0.02);
  EXPECT_NEAR(c.h().status().pose.x + 1.0, c.robot().pose().x, 0.005);
  EXPECT_NEAR(c.h().status().pose.y + 1.0, c.robot().pose().y, 0.005);
  EXPECT_EQ(c.body().collisions(), 0U);
}

double travel(double time_scale) {
  Coupled c(time_scale, {0.5, 2.0, 0.0});
  c.h().run(2.0, [&] { (void)c.h().controller().command_velocity({0.2, 0.0}, c.h().now()); });
  c.h().controller().command_stop();
  c.h().run(1.0);
  EXPECT_NEAR(c.h().status().pose.x + 0.5, c.robot().pose().x, 0.005) << "odometry sees the scaled motion";
  return c.robot().pose().x - 0.5;
}

TEST(DriveCoupling, TheTimeScaleSpeedsUpTheMotion) {
  const double real_time = travel(1.0);
  const double fast = travel(3.0);
  EXPECT_GT(real_time, 0.3);
  EXPECT_NEAR(fast / real_time, 3.0, 0.15);
}

TEST(DriveCoupling, AWallStopsTheWorldsRobotNotTheDeadReckoning) {
  Coupled c(1.0, {5.0, 2.0, 0.0});
  c.h().run(4.0, [&] { (void)c.h().controller().command_velocity({0.3, 0.0}, c.h().now()); });
  EXPECT_NEAR(c.robot().pose().x, 5.75, 1e-3);
  EXPECT_EQ(c.body().collisions(), 1U);
  EXPECT_GT(c.h().emulator().ground_truth().x, 1.0);  // the wheels' own integration: 1.2 m from 0
}

TEST(DriveCoupling, SlipTurnsTheWorldsRobotWhileTheOdometryDrivesStraight) {
  Coupled c(1.0, {0.5, 2.0, 0.0}, 0.1);  // the left wheel loses 10 % of its travel
  c.h().run(2.0, [&] { (void)c.h().controller().command_velocity({0.2, 0.0}, c.h().now()); });
  c.h().controller().command_stop();
  c.h().run(1.0);
  const double odom_x = c.h().status().pose.x;
  EXPECT_GT(odom_x, 0.3);
  EXPECT_NEAR(c.h().status().pose.theta, 0.0, 1e-6);
  // The true left travel is 0.9 of the motor's: the robot turns left by
  // 0.1 * travel / track.
  EXPECT_NEAR(c.robot().pose().theta, 0.1 * odom_x / 0.4, 0.002);
  EXPECT_GT(c.robot().pose().y, 2.0);
}

// At speed-up K the controller (config/base.yaml's limits, planned for real
// time) brakes K times too late, so it ends a path off its goal; the world
// and the odometry still agree, which is the simulator's part. The figures
// are printed for choosing a demo's K.
TEST(DriveCoupling, AtEverySpeedUpTheOdometryStaysTrueWhileTheFollowersEndErrorGrows) {
  for (const double k : {1.0, 2.0, 3.0}) {
    Coupled c(k, {1.0, 1.0, 0.0});
    const std::vector<base::Waypoint> path{{3.0, 0.0}, {3.0, 2.0}, {0.5, 2.0}};
    ASSERT_EQ(c.h().controller().command_path(path, 0.0, c.h().now()), base::BaseController::CommandResult::kAccepted);
    const double t = c.h().run(
        60.0, [&] { c.h().controller().keep_alive(c.h().now()); },
        [&] { return c.h().status().state == BaseState::kReady && !c.h().controller().follower().active(); });
    c.h().run(0.5);
    const core::Pose2 p = c.robot().pose();
    const double yaw_error = std::remainder(p.theta, 2 * std::numbers::pi);
    std::printf(
        "[ figures ] speed-up %.0f: 7.5 m path in %.1f s of controller time, ends %.3f m and %.3f rad off its goal\n",
        k, t, std::hypot(p.x - 1.5, p.y - 3.0), yaw_error);
    EXPECT_EQ(c.h().status().state, BaseState::kReady);
    EXPECT_FALSE(c.h().controller().follower().active());
    EXPECT_EQ(c.body().collisions(), 0U);
    EXPECT_NEAR(c.h().status().pose.x + 1.0, p.x, 0.005);
    EXPECT_NEAR(c.h().status().pose.y + 1.0, p.y, 0.005);
    EXPECT_NEAR(std::remainder(c.h().status().pose.theta - p.theta, 2 * std::numbers::pi), 0.0, 0.005);
    if (k == 1.0) {
      EXPECT_LT(std::hypot(p.x - 1.5, p.y - 3.0), 0.01);
    }
  }
}

}  // namespace
}  // namespace nbvscout::hil
