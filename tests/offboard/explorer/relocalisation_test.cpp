// ExplorationSession after a new robot boot (issue 13, item 2), on
// hand-made events: the robot program restarts mid-drive, so its odometry
// frame starts again at (0, 0, 0) where the robot stands. The session must
// send no motion until a 360 deg view of the new boot is aligned to the
// layout with no odometry prior, then carry the goal into the new frame; a
// view that does not align keeps the robot still and is taken again, and
// too many end the run. And path_m survives a restart of the NBV process
// (issue 13, item 10).
#include <gtest/gtest.h>

#include <numbers>
#include <sstream>

#include "offboard/explorer/exploration_session.hpp"
#include "offboard/layout/model_json.hpp"
#include "tests/offboard/explorer/session_fixture.hpp"

namespace nbvscout::explorer {
namespace {

using link::CommandKind;
using test::count_of;
using test::count_records;
using test::last_of;
using test::Rig;

std::size_t motion_commands(const Output& out) {
  return count_of(out, CommandKind::kWaypointPath) + count_of(out, CommandKind::kRotate);
}

// Connects (boot 1), takes the first view and drives half way along the
// first leg of the path (80 %): the session is driving.
void drive_half_way(Rig& rig, ExplorationSession& s, Output& out) {
  rig.boot = 1;
  const std::size_t before = out.records.size();
  s.on_connected(rig.t, rig.boot, out);
  rig.keep(out, before);
  rig.view(s, out);
  ASSERT_EQ(s.phase(), Phase::kDriving) << s.message();
  const link::Command* path = last_of(out, CommandKind::kWaypointPath);
  ASSERT_NE(path, nullptr);
  const core::Vec2 from = rig.odometry().translation();
  const core::Vec2 to{path->waypoints[0].x_m, path->waypoints[0].y_m};
  for (int k = 1; k <= 8; ++k) {
    rig.t += 0.5;
    rig.drive_to_odometry(from + (0.1 * k) * (to - from));
    rig.feed_status(s, link::RobotState::kMoving, out);
  }
}

// The robot program restarts: a new boot whose odometry is (0, 0, 0) at
// the robot's pose now, which `moved` displaces from where it was last
// seen (the robot was pushed while the program was down).
void reboot(Rig& rig, ExplorationSession& s, Output& out, const core::Pose2& moved = {}) {
  s.on_disconnected(rig.t, out);
  rig.truth = rig.truth.compose(moved);
  rig.drift = rig.truth.inverse();
  rig.boot = 2;
  rig.t += 3.0;
  const std::size_t before = out.records.size();
  s.on_connected(rig.t, rig.boot, out);
  rig.keep(out, before);
}

void expect_frame_found(const ExplorationSession& s, const Rig& rig) {
  const core::Pose2 to = s.to_odometry();
  const core::Vec2 here = rig.truth.translation();
  EXPECT_NEAR(to.apply(here).x, rig.drift.apply(here).x, 0.03);
  EXPECT_NEAR(to.apply(here).y, rig.drift.apply(here).y, 0.03);
  EXPECT_NEAR(core::wrap_angle(to.theta - rig.drift.theta), 0.0, 0.02);
}

TEST(Relocalisation, ANewBootSendsNoMotionUntilItsViewIsAlignedThenTheGoalGoesOn) {
  Rig rig;
  rig.params.path_record_m = 0.02;
  ExplorationSession s(rig.params, rig.layout, rig.planner);
  Output out;
  drive_half_way(rig, s, out);
  const core::Vec2 goal = *s.goal();
  // The same boot reconnecting is no restart: the path goes out at once.
  out.clear();
  s.on_disconnected(rig.t, out);
  s.on_connected(rig.t + 0.5, rig.boot, out);
  EXPECT_EQ(count_of(out, CommandKind::kWaypointPath), 1U);
  EXPECT_EQ(count_records(out, SessionRecordKind::kRobotBoot), 0U);
  EXPECT_EQ(s.robot_boots(), 1U);
  // Pushed 0.3 m and turned 0.6 rad while the program was down: the old
  // odometry would be wrong by that, and the new one starts at zero.
  out.clear();
  reboot(rig, s, out, core::Pose2{0.2, -0.2, 0.6});
  EXPECT_EQ(s.phase(), Phase::kRelocalising);
  EXPECT_EQ(s.robot_boots(), 2U);
  EXPECT_EQ(count_records(out, SessionRecordKind::kRobotBoot), 1U);
  EXPECT_EQ(count_of(out, CommandKind::kView360), 1U);
  EXPECT_EQ(motion_commands(out), 0U);
  // Statuses, ticks past the resend period, a user's goal, and three of the
  // view's stops: still no motion.
  for (int k = 0; k < 4; ++k) {
    rig.t += 0.5;
    rig.feed_status(s, link::RobotState::kIdle, out);
    s.on_tick(rig.t, out);
  }
  s.on_request(rig.t, Request{3, RequestKind::kGoTo, goal, false}, out);
  ASSERT_EQ(out.answers.size(), 1U);
  EXPECT_FALSE(out.answers[0].accepted);
  rig.view(s, out, 3);
  EXPECT_EQ(s.phase(), Phase::kRelocalising);
  EXPECT_EQ(motion_commands(out), 0U);
  EXPECT_EQ(count_records(out, SessionRecordKind::kModel), 0U);  // held, not merged
  // A kPath record amid the held stops (the robot crept 3 cm while
  // turning): replay must still pair the stops with their records.
  rig.truth.x += 0.03;
  rig.feed_status(s, link::RobotState::kIdle, out);
  ASSERT_EQ(count_records(out, SessionRecordKind::kPath), 1U);
  // The fourth stop: aligned with no prior, merged, and the goal goes on.
  rig.view(s, out, 1, 4);
  ASSERT_EQ(s.relocalisations(), 1U) << s.message();
  EXPECT_EQ(s.relocalisation_failures(), 0U);
  EXPECT_EQ(count_records(out, SessionRecordKind::kRelocalised), 1U);
  EXPECT_EQ(count_records(out, SessionRecordKind::kModel), 4U);
  EXPECT_EQ(s.phase(), Phase::kDriving);
  ASSERT_TRUE(s.goal().has_value());
  EXPECT_EQ(*s.goal(), goal);
  expect_frame_found(s, rig);
  EXPECT_EQ(motion_commands(out), 0U);  // the path is made from the robot's first Status
  out.clear();
  rig.feed_status(s, link::RobotState::kIdle, out);
  const link::Command* p = last_of(out, CommandKind::kWaypointPath);
  ASSERT_NE(p, nullptr);
  // In the new frame: the goal where the robot's new odometry puts it.
  const core::Vec2 g = rig.drift.apply(goal);
  EXPECT_NEAR(p->waypoints[p->waypoint_count - 1].x_m, g.x, 0.05);
  EXPECT_NEAR(p->waypoints[p->waypoint_count - 1].y_m, g.y, 0.05);
  // A restarted NBV process rebuilds the same state from the journal.
  ExplorationSession b(rig.params, rig.layout, rig.planner);
  rig.replay(b);
  std::ostringstream ja;
  std::ostringstream jb;
  layout::write_model_json(s.model(), ja);
  layout::write_model_json(b.model(), jb);
  EXPECT_EQ(ja.str(), jb.str());
  EXPECT_EQ(b.relocalisations(), 1U);
  EXPECT_EQ(b.robot_boots(), 2U);
  EXPECT_EQ(b.robot_boot_id(), 2U);
  EXPECT_NEAR(b.to_odometry().x, s.to_odometry().x, 1e-12);
  EXPECT_NEAR(b.to_odometry().theta, s.to_odometry().theta, 1e-12);
  Output ob;
  b.on_connected(0.0, 2, ob);
  EXPECT_EQ(b.phase(), Phase::kDriving);
  EXPECT_EQ(count_of(ob, CommandKind::kView360), 0U);
}

TEST(Relocalisation, ANewBootDuringAViewFinishesThatViewWhenFound) {
  Rig rig;
  rig.boot = 1;
  ExplorationSession s(rig.params, rig.layout, rig.planner);
  Output out;
  s.on_connected(0.0, rig.boot, out);
  rig.view(s, out, 2);  // the program dies after two stops
  out.clear();
  // ... and the robot is turned by 115 deg meanwhile: far beyond the
  // 45 deg the odometry-primed alignment would consider.
  reboot(rig, s, out, core::Pose2{0.25, 0.2, 2.0});
  EXPECT_EQ(s.phase(), Phase::kRelocalising);
  rig.view(s, out);
  EXPECT_EQ(s.relocalisations(), 1U) << s.message();
  EXPECT_EQ(s.views(), 1U);  // the relocalisation view is this position's view
  EXPECT_EQ(s.phase(), Phase::kDriving);
  expect_frame_found(s, rig);
}

TEST(Relocalisation, AViewThatDoesNotAlignKeepsTheRobotStillAndTooManyEndTheRun) {
  Rig rig;
  rig.params.relocalise_attempts = 2;
  ExplorationSession s(rig.params, rig.layout, rig.planner);
  Output out;
  drive_half_way(rig, s, out);
  out.clear();
  reboot(rig, s, out);
  // Somewhere else: a hexagonal room 1.4 m across, nothing like the layout.
  const core::Vec2 c = rig.truth.translation();
  rig.scene.walls.clear();
  for (int k = 0; k < 6; ++k) {
    const double a0 = k * std::numbers::pi / 3.0;
    const double a1 = (k + 1) * std::numbers::pi / 3.0;
    rig.scene.walls.push_back({{c.x + 1.4 * std::cos(a0), c.y + 1.4 * std::sin(a0)},
                               {c.x + 1.4 * std::cos(a1), c.y + 1.4 * std::sin(a1)}});
  }
  const std::size_t views_before = s.model().views.size();
  out.clear();
  rig.view(s, out);
  EXPECT_EQ(s.relocalisations(), 0U);
  EXPECT_EQ(s.relocalisation_failures(), 1U);
  EXPECT_EQ(count_records(out, SessionRecordKind::kRelocalisationFailed), 1U);
  EXPECT_EQ(s.phase(), Phase::kRelocalising);
  EXPECT_EQ(count_of(out, CommandKind::kView360), 1U);  // another view, from where it stands
  EXPECT_EQ(motion_commands(out), 0U);
  EXPECT_EQ(s.model().views.size(), views_before);  // nothing merged at a guess
  EXPECT_NE(s.message().find("relocalisation failed"), std::string::npos) << s.message();
  out.clear();
  rig.view(s, out);
  EXPECT_EQ(s.relocalisation_failures(), 2U);
  EXPECT_EQ(s.phase(), Phase::kComplete);
  EXPECT_NE(s.stop_reason().find("relocalisation failed"), std::string::npos) << s.stop_reason();
  EXPECT_EQ(motion_commands(out), 0U);
  ASSERT_FALSE(out.commands.empty());
  EXPECT_EQ(out.commands.back().kind, CommandKind::kStop);
  EXPECT_EQ(s.model().views.size(), views_before);
}

TEST(Relocalisation, ARestartedProcessKeepsThePathDrivenSinceTheLastView) {
  Rig rig;
  ExplorationSession a(rig.params, rig.layout, rig.planner);
  Output out;
  drive_half_way(rig, a, out);
  const double driven = a.path_m();
  ASSERT_GT(driven, 3.0 * rig.params.path_record_m);
  ExplorationSession b(rig.params, rig.layout, rig.planner);
  rig.replay(b);
  // What the journal holds is within one path_record_m of the path driven...
  EXPECT_NEAR(b.path_m(), driven, rig.params.path_record_m);
  // ... and the robot's next Status brings the rest in.
  Output ob;
  b.on_connected(rig.t, rig.boot, ob);
  rig.t += 0.5;
  b.on_status(rig.t, rig.status(link::RobotState::kMoving), ob);
  a.on_status(rig.t, rig.status(link::RobotState::kMoving), out);
  EXPECT_NEAR(b.path_m(), a.path_m(), 1e-9);
}

TEST(SessionRecord, RelocalisationAndPathRecordsRoundTrip) {
  std::string error;
  SessionRecord boot;
  boot.kind = SessionRecordKind::kRobotBoot;
  boot.robot_boot_id = 0xFEDCBA9876543210ULL;
  boot.relocalise = true;
  boot.pose = core::Pose2{1.5, -0.25, 2.0};
  const auto bb = decode_session_record(encode_session_record(boot), error);
  ASSERT_TRUE(bb.has_value()) << error;
  EXPECT_EQ(bb->robot_boot_id, boot.robot_boot_id);  // all 64 bits
  EXPECT_TRUE(bb->relocalise);
  EXPECT_NEAR(bb->pose.theta, 2.0, 1e-15);
  SessionRecord path;
  path.kind = SessionRecordKind::kPath;
  path.path_m = 3.25;
  path.robot_boot_id = 7;
  path.pose = core::Pose2{0.5, 0.25, -1.0};
  const auto pb = decode_session_record(encode_session_record(path), error);
  ASSERT_TRUE(pb.has_value()) << error;
  EXPECT_NEAR(pb->path_m, 3.25, 1e-15);
  EXPECT_EQ(pb->robot_boot_id, 7U);
  EXPECT_NEAR(pb->pose.x, 0.5, 1e-15);
  SessionRecord failed;
  failed.kind = SessionRecordKind::kRelocalisationFailed;
  failed.count = 2;
  failed.quality = 0.125;
  failed.reason = "quality below explorer.relocalise_min_quality";
  const auto fb = decode_session_record(encode_session_record(failed), error);
  ASSERT_TRUE(fb.has_value()) << error;
  EXPECT_EQ(fb->count, 2U);
  EXPECT_EQ(fb->reason, failed.reason);
  const std::string bad = R"({"kind":"robot_boot","boot":"12","relocalise":true,"pose":[0,0,0]})";
  EXPECT_FALSE(decode_session_record(std::span(reinterpret_cast<const std::uint8_t*>(bad.data()), bad.size()), error));
}

}  // namespace
}  // namespace nbvscout::explorer
