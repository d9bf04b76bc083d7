// The onboard protective stop with the real programs: nbvscout-sim (world,
// LMS on a pty, drives on the virtual CAN bus) and nbvscout-onboard, with
// the test as the base's end of the authenticated link (LinkBase, real TCP
// on loopback). A path straight into a wall, repeated as the planner
// repeats it: the base must come to rest with at least 5 cm between its
// disc and the wall (the simulator's ground truth against the floor plan),
// no collision, and the Status must report the stop. The repeats must not
// release it; a new command away from the wall must move the robot again.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <sys/stat.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <fstream>
#include <iostream>
#include <limits>
#include <numbers>
#include <thread>

#include "offboard_link/status.hpp"
#include "sim/world/floor_plan.hpp"
#include "sim/world/geometry.hpp"
#include "tests/e2e/hil_rig.hpp"
#include "tests/onboard/app/link_base.hpp"

namespace {

using nbvscout::e2e_test::HilRig;
using Clock = std::chrono::steady_clock;
namespace link = nbvscout::link;

const std::string kMap = std::string(NBVSCOUT_SOURCE_DIR) + "/sim/world/maps/two_rooms.yaml";
// In the left room, facing its west wall (x = 0) 1.5 m away, 1.75 m from the
// north and south walls: a straight path west runs into that wall.
const nbvscout::core::Pose2 kStart{1.5, 1.75, std::numbers::pi};
constexpr double kRadius = 0.25;  // config/robot_geometry.yaml

link::Command path_to(double x, double y) {
  link::Command c;
  c.kind = link::CommandKind::kWaypointPath;
  c.waypoint_count = 1;
  c.waypoints[0] = link::Waypoint{x, y, 0.5};
  return c;
}

// The distance from the robot's disc to the nearest wall (ground truth).
double clearance(const nbvscout::world::FloorPlan& plan, const nlohmann::json& state) {
  const nbvscout::core::Vec2 p{state["x"].get<double>(), state["y"].get<double>()};
  double d = std::numeric_limits<double>::infinity();
  for (const nbvscout::world::Segment& w : plan.walls()) d = std::min(d, nbvscout::world::point_segment_distance(p, w.a, w.b));
  return d - kRadius;
}

TEST(HilProtectiveStopTest, APathIntoAWallStopsShortOfItAndOnlyANewClearCommandMovesAgain) {
  std::string error;
  const std::optional<nbvscout::world::FloorPlan> plan =
      nbvscout::world::FloorPlan::load(kMap, nbvscout::world::MapLoadParams{}, error);
  ASSERT_TRUE(plan) << error;
  HilRig rig(kMap, kStart);
  ASSERT_TRUE(rig.ok());
  {
    std::ofstream key(rig.dir() / "link.key");  // the LinkBase's key
    key << nbvscout::onboard_test::kKeyHex;
  }
  ::chmod((rig.dir() / "link.key").c_str(), 0600);
  nbvscout::onboard_test::LinkBase base;
  ASSERT_TRUE(base.start());
  ASSERT_TRUE(rig.start_sim(error)) << error;
  ASSERT_TRUE(rig.start_onboard(base.port(), error)) << error;

  const auto wait = [&](auto pred, double seconds) {
    const auto until = Clock::now() + std::chrono::duration<double>(seconds);
    while (Clock::now() < until) {
      rig.pump();
      if (pred()) return true;
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    return false;
  };
  const auto status = [&] { return base.last_status().value_or(link::Status{}); };
  const auto stopped = [&] { return (status().faults & link::fault::kProtectiveStop) != 0; };
  ASSERT_TRUE(wait([&] { return base.connected() && base.last_status().has_value(); }, 20.0))
      << "the robot did not connect";
  ASSERT_TRUE(wait([&] { return rig.latest_sim_state().has_value(); }, 5.0));
  const double clearance_at_start = clearance(*plan, *rig.latest_sim_state());

  // 2.5 m straight ahead (odometry frame: x forward at power-on), 1 m beyond
  // the wall; sent again every 0.4 s as the planner does (the robot's
  // motion watchdog is 1 s).
  const link::Command into_wall = path_to(2.5, 0.0);
  auto last_send = Clock::now() - std::chrono::seconds(1);
  const auto resend = [&](const link::Command& c) {
    if (Clock::now() - last_send >= std::chrono::milliseconds(400)) {
      ASSERT_TRUE(base.send(c));
      last_send = Clock::now();
    }
  };
  ASSERT_TRUE(wait([&] {
    resend(into_wall);
    return stopped() && std::abs(status().speed_m_s) < 0.005;
  }, 20.0)) << "no protective stop to rest; status state " << static_cast<int>(status().state) << " faults "
            << status().faults;
  EXPECT_EQ(status().state, link::RobotState::kStopped);
  EXPECT_EQ(status().get(link::StatusCounter::kProtectiveStops), 1U);

  // The repeats of the same path (new command ids, first segment still
  // blocked) must not move it: 2 s more of them.
  const auto repeats_until = Clock::now() + std::chrono::seconds(2);
  ASSERT_TRUE(wait([&] {
    resend(into_wall);
    return Clock::now() > repeats_until;
  }, 5.0));
  ASSERT_TRUE(wait([&] { return rig.latest_sim_state().has_value(); }, 1.0));
  const nlohmann::json at_rest = *rig.latest_sim_state();
  const double rest_clearance = clearance(*plan, at_rest);
  std::cout << "[ stop ] clearance at start " << clearance_at_start << " m; at rest " << rest_clearance
            << " m from the disc to the wall (pose " << at_rest["x"] << ", " << at_rest["y"] << "), speed "
            << at_rest["v"] << " m/s, refusals " << status().get(link::StatusCounter::kProtectiveRefusals) << "\n";
  EXPECT_GE(rest_clearance, 0.05);
  EXPECT_LT(rest_clearance, clearance_at_start - 0.5) << "the robot drove toward the wall";
  EXPECT_LT(std::abs(at_rest["v"].get<double>()), 0.01);
  EXPECT_EQ(at_rest["collisions"].get<int>(), 0);
  EXPECT_TRUE(stopped()) << "a repeat released the stop";
  EXPECT_GE(status().get(link::StatusCounter::kProtectiveRefusals), 3U);

  // A new command away from the wall (back toward the start, behind the
  // robot): it turns in place, then drives; the stop is cleared.
  // Repeated as the planner repeats it (the 1 s motion watchdog).
  const link::Command away = path_to(0.5, 0.0);
  last_send = Clock::now() - std::chrono::seconds(1);
  ASSERT_TRUE(wait([&] {
    resend(away);
    return !stopped();
  }, 5.0)) << "the new command did not clear the stop";
  ASSERT_TRUE(wait([&] {
    resend(away);
    const std::optional<nlohmann::json> s = rig.latest_sim_state();
    return s && clearance(*plan, *s) > rest_clearance + 0.3;
  }, 15.0)) << "the robot did not move away from the wall";
  ASSERT_TRUE(base.send(link::Command{}));  // kStop

  const std::optional<int> sim_status = rig.stop_robot();
  EXPECT_EQ(HilRig::count_type(rig.sim().output(), "collision"), 0U);
  EXPECT_EQ(sim_status.value_or(-1), 0) << "nbvscout-sim exits 3 after a collision";
  // The onboard program's exit report counts the stop (its stderr has the
  // "protective stop: engaged" and "... cleared" lines).
  const nlohmann::json report = rig.onboard_report();
  ASSERT_TRUE(report.is_object());
  EXPECT_EQ(report.value("protective_stops", -1), 1);
  EXPECT_GE(report.value("protective_refusals", 0), 3);
  EXPECT_GT(report.value("field_checks", 0), 100);
  if (::testing::Test::HasFailure()) rig.print_tails(std::cout);
}

}  // namespace
