// SimulatedRobot on a hand-made room: a 360 deg view gives four view-stop
// models at quarter turns, taken at rest where the robot stands; a waypoint
// path kept alive as the session does is followed and the Status odometry
// ends at the goal; without resends the watchdog stops it; a path into a
// wall is a collision without the protective stop, and with it the robot
// rests short of the wall; in continuous mode a scan's model is streamed
// at the speed mode's rate while no view runs.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "sim/explore_bench/simulated_robot.hpp"
#include "sim/world/floor_plan.hpp"

namespace nbvscout::explore_bench {
namespace {

constexpr double kPi = std::numbers::pi;

class SimulatedRobotTest : public ::testing::Test {
 protected:
  // A 6 m x 4 m room; the robot at (2, 2) facing +x.
  SimulatedRobotTest()
      : plan_(world::FloorPlan::from_rings(std::vector<world::Ring>{{{0, 0}, {6, 0}, {6, 4}, {0, 4}}}, "room")),
        body_(plan_, 0.25),
        laser_(plan_.index(), world::LaserParams{}) {
    EXPECT_EQ(body_.place({2.0, 2.0, 0.0}), world::PlaceStatus::kOk);
  }

  SimulatedRobot make(bool protective_stop = true) {
    SimulatedRobotParams p;
    p.protective_stop = protective_stop;
    return SimulatedRobot(body_, laser_, p);
  }

  static link::Command path(std::initializer_list<core::Vec2> points, std::uint32_t id) {
    link::Command c;
    c.kind = link::CommandKind::kWaypointPath;
    c.command_id = id;
    for (const core::Vec2& p : points) c.waypoints[c.waypoint_count++] = link::Waypoint{p.x, p.y, 0.3};
    return c;
  }

  // Steps `seconds`, resending `resend` every 0.4 s when given, as
  // ExplorationSession does: a new command id, and the waypoints within
  // 0.15 m of the robot's odometry left out for good.
  void run(SimulatedRobot& robot, double seconds, RobotOutput& all, const link::Command* resend = nullptr) {
    const double end = robot.time_s() + seconds;
    double next_send = robot.time_s() + 0.4;
    std::uint32_t id = resend != nullptr ? resend->command_id : 0;
    link::Command c = resend != nullptr ? *resend : link::Command{};
    while (robot.time_s() < end) {
      RobotOutput out;
      robot.step(out);
      for (const link::LocalModel& m : out.models) all.models.push_back(m);
      for (const link::Status& s : out.statuses) all.statuses.push_back(s);
      if (resend != nullptr && robot.time_s() >= next_send) {
        c.command_id = ++id;
        const core::Pose2 at = robot.odometry();
        std::size_t skip = 0;
        while (skip + 1 < c.waypoint_count &&
               std::hypot(c.waypoints[skip].x_m - at.x, c.waypoints[skip].y_m - at.y) < 0.15) {
          ++skip;
        }
        for (std::size_t i = skip; i < c.waypoint_count; ++i) c.waypoints[i - skip] = c.waypoints[i];
        c.waypoint_count = static_cast<std::uint8_t>(c.waypoint_count - skip);
        robot.command(c);
        next_send += 0.4;
      }
    }
  }

  world::FloorPlan plan_;
  world::DiffDriveRobot body_;
  world::SimulatedLaser laser_;
};

TEST_F(SimulatedRobotTest, AViewGivesFourStopModelsAtQuarterTurns) {
  SimulatedRobot robot = make();
  link::Command view;
  view.kind = link::CommandKind::kView360;
  view.command_id = 1;
  robot.command(view);
  RobotOutput all;
  run(robot, 20.0, all);
  ASSERT_EQ(all.models.size(), 4U);
  for (std::size_t k = 0; k < 4; ++k) {
    const link::LocalModel& m = all.models[k];
    EXPECT_EQ(m.view_stop, k + 1);
    EXPECT_EQ(m.model_seq, k + 1);
    EXPECT_NEAR(m.odometry.theta, 0.5 * kPi * static_cast<double>(k), 0.02) << "stop " << k + 1;
    EXPECT_NEAR(m.odometry.x, 0.0, 1e-9);  // a turn in place
    EXPECT_NEAR(m.odometry.y, 0.0, 1e-9);
    EXPECT_GT(m.polyline_count, 0U) << "the room's walls are in every scan";
    EXPECT_NEAR(m.sensor.fov_rad, kPi, 1e-6);
    EXPECT_EQ(m.sensor.max_range_m, 8.0);
  }
  // Sensing while the view lasts; after the fourth turn the robot rests at the heading it started from.
  EXPECT_EQ(all.statuses.front().state, link::RobotState::kSensing);
  EXPECT_FALSE(robot.view_active());
  EXPECT_EQ(all.statuses.back().state, link::RobotState::kIdle);
  // Each quarter turn ends within the follower's heading tolerance (0.01 rad) of
  // a target taken from where the last one ended: four of them, 0.04 rad.
  EXPECT_NEAR(all.statuses.back().odometry.theta, 2.0 * kPi, 0.04);
  // Each stop's scan is taken after settling at rest: 4 stops of 0.2 s and 4 quarter turns of over 1.5 s each.
  EXPECT_GT(all.models[3].stamp_s - all.models[0].stamp_s, 3 * (0.2 + 1.5));
}

TEST_F(SimulatedRobotTest, APathKeptAliveIsFollowedToItsGoal) {
  SimulatedRobot robot = make();
  const link::Command c = path({{1.0, 0.0}, {1.0, 1.0}}, 1);
  robot.command(c);
  RobotOutput all;
  run(robot, 20.0, all, &c);
  ASSERT_FALSE(all.statuses.empty());
  const link::Status& last = all.statuses.back();
  EXPECT_NEAR(last.odometry.x, 1.0, 0.02);
  EXPECT_NEAR(last.odometry.y, 1.0, 0.02);
  EXPECT_EQ(last.state, link::RobotState::kIdle);
  EXPECT_TRUE(robot.at_rest());
  EXPECT_TRUE(all.models.empty()) << "only a view's scans are models";
  // The odometry is the true pose relative to the power-on pose (2, 2, 0).
  EXPECT_NEAR(body_.pose().x, 3.0, 0.02);
  EXPECT_NEAR(body_.pose().y, 3.0, 0.02);
  EXPECT_EQ(robot.collisions(), 0U);
}

TEST_F(SimulatedRobotTest, ContinuousModeStreamsModelsWhileDrivingAndNotDuringAView) {
  SimulatedRobot robot = make();
  link::Command on;
  on.kind = link::CommandKind::kSetContinuous;
  on.continuous = true;
  robot.command(on);
  link::Command rate;
  rate.kind = link::CommandKind::kSetSpeedMode;
  rate.scans_per_s = 5;
  robot.command(rate);
  const link::Command c = path({{1.0, 0.0}}, 1);
  robot.command(c);
  RobotOutput all;
  run(robot, 4.0, all, &c);
  // 5 scans/s for 4 s, each with the odometry it was taken at.
  ASSERT_GE(all.models.size(), 19U);
  ASSERT_LE(all.models.size(), 21U);
  for (std::size_t k = 0; k < all.models.size(); ++k) {
    EXPECT_EQ(all.models[k].view_stop, 0U);
    EXPECT_EQ(all.models[k].model_seq, k + 1);
    EXPECT_GT(all.models[k].polyline_count, 0U);
    if (k > 0) {
      EXPECT_NEAR(all.models[k].stamp_s - all.models[k - 1].stamp_s, 0.2, 0.021);
    }
  }
  EXPECT_GT(all.models.back().odometry.x, 0.9);  // taken along the way
  EXPECT_LT(all.models.front().odometry.x, 0.1);
  // A view: its four stops only, none streamed while it lasts.
  link::Command view;
  view.kind = link::CommandKind::kView360;
  view.command_id = 50;
  robot.command(view);
  all.clear();
  while (robot.view_active() || all.models.empty()) {
    RobotOutput out;
    robot.step(out);
    for (const link::LocalModel& m : out.models) all.models.push_back(m);
    ASSERT_LT(robot.time_s(), 60.0);
  }
  // (Streaming resumes in the cycle the view ends.)
  std::vector<const link::LocalModel*> stops;
  for (const link::LocalModel& m : all.models) {
    if (m.view_stop != 0) stops.push_back(&m);
  }
  ASSERT_EQ(stops.size(), 4U);
  for (std::size_t k = 0; k < 4; ++k) EXPECT_EQ(stops[k]->view_stop, k + 1);
  for (const link::LocalModel& m : all.models) {
    if (m.view_stop == 0) {
      EXPECT_GT(m.stamp_s, stops[3]->stamp_s);
    }
  }
}

TEST_F(SimulatedRobotTest, WithoutResendsTheWatchdogStopsThePath) {
  SimulatedRobot robot = make();
  robot.command(path({{3.0, 0.0}}, 1));
  RobotOutput all;
  run(robot, 5.0, all);
  const link::Status& last = all.statuses.back();
  EXPECT_EQ(last.state, link::RobotState::kStopped);
  EXPECT_NE(last.faults & link::fault::kMotionWatchdog, 0U);
  EXPECT_LT(last.odometry.x, 0.5);  // 1 s of motion at most, then braking
  EXPECT_GT(last.odometry.x, 0.05);
}

TEST_F(SimulatedRobotTest, APathIntoAWallIsACollisionWithoutTheProtectiveStop) {
  SimulatedRobot robot = make(false);
  const link::Command c = path({{4.5, 0.0}}, 1);  // the wall is at x = 6 in the map, 4 m ahead
  robot.command(c);
  RobotOutput all;
  bool fault = false;
  const double end = 30.0;
  std::uint32_t id = 1;
  while (robot.time_s() < end) {
    RobotOutput out;
    robot.step(out);
    for (const link::Status& s : out.statuses) fault = fault || s.state == link::RobotState::kFault;
    if (std::fmod(robot.time_s(), 0.4) < 0.02) {
      link::Command again = c;
      again.command_id = ++id;
      robot.command(again);
    }
  }
  EXPECT_EQ(robot.collisions(), 1U) << "pushing on against the same wall is one collision";
  EXPECT_TRUE(fault) << "the drives fault on the wall";
  EXPECT_NEAR(body_.pose().x, 6.0 - 0.25, 0.01);
}

TEST_F(SimulatedRobotTest, TheProtectiveStopRestsShortOfTheWall) {
  SimulatedRobot robot = make(true);
  const link::Command c = path({{4.5, 0.0}}, 1);
  robot.command(c);
  RobotOutput all;
  run(robot, 30.0, all, &c);
  EXPECT_EQ(robot.collisions(), 0U);
  EXPECT_TRUE(robot.protective_stop());
  EXPECT_GE(robot.protective_stops(), 1U);
  EXPECT_GT(robot.protective_refusals(), 0U) << "the resent path stays blocked";
  const link::Status& last = all.statuses.back();
  EXPECT_EQ(last.state, link::RobotState::kStopped);
  EXPECT_NE(last.faults & link::fault::kProtectiveStop, 0U);
  const double gap = 6.0 - 0.25 - body_.pose().x;
  std::printf("[ simulated robot ] rests %.3f m from the wall\n", gap);
  EXPECT_GE(gap, 0.03);
  EXPECT_LE(gap, 0.5);
}

}  // namespace
}  // namespace nbvscout::explore_bench
