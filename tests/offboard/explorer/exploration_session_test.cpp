#include "offboard/explorer/exploration_session.hpp"

#include <gtest/gtest.h>

#include <sstream>

#include "offboard/explorer/session_record.hpp"
#include "offboard/layout/model_json.hpp"
#include "tests/offboard/explorer/session_fixture.hpp"

namespace nbvscout::explorer {
namespace {

using test::count_of;
using test::count_records;
using test::last_of;
using test::Rig;
using link::CommandKind;

// Connects and takes the first 360 deg view; the session is then driving.
void first_view(Rig& rig, ExplorationSession& s, Output& out) {
  s.on_connected(rig.t, out);
  rig.view(s, out);
}

// Drives to the end of the latest path sent and reports the robot idle
// there; `out` is cleared first, so it then holds what arrival caused.
void arrive(Rig& rig, ExplorationSession& s, Output& out) {
  const link::Command path = *last_of(out, CommandKind::kWaypointPath);
  rig.drive_to_odometry({path.waypoints[path.waypoint_count - 1].x_m, path.waypoints[path.waypoint_count - 1].y_m});
  out.clear();
  rig.feed_status(s, link::RobotState::kIdle, out);
}

TEST(ExplorationSession, ConnectSensePlanDrive) {
  Rig rig;
  ExplorationSession s(rig.params, rig.layout, rig.planner);
  EXPECT_EQ(s.phase(), Phase::kWaitingForRobot);
  Output out;
  s.on_connected(0.0, out);
  EXPECT_EQ(s.phase(), Phase::kSensing);
  ASSERT_NE(last_of(out, CommandKind::kView360), nullptr);
  EXPECT_NEAR(last_of(out, CommandKind::kView360)->rate_rad_s, rig.params.view_rate_rad_s, 1e-12);
  // Tracking while driving (the default) asks the robot to stream 5 scans/s.
  ASSERT_NE(last_of(out, CommandKind::kSetContinuous), nullptr);
  EXPECT_TRUE(last_of(out, CommandKind::kSetContinuous)->continuous);
  ASSERT_NE(last_of(out, CommandKind::kSetSpeedMode), nullptr);
  EXPECT_EQ(last_of(out, CommandKind::kSetSpeedMode)->scans_per_s, 5U);
  out.clear();
  rig.view(s, out, 3);
  EXPECT_EQ(s.phase(), Phase::kSensing);  // three stops: the view is not done
  EXPECT_EQ(count_records(out, SessionRecordKind::kModel), 3U);
  rig.view(s, out, 1, 4);
  EXPECT_EQ(s.views(), 1U);
  ASSERT_EQ(out.views_done.size(), 1U);
  EXPECT_NEAR(out.views_done[0].position.x, 2.0, 0.05);
  EXPECT_EQ(count_records(out, SessionRecordKind::kViewDone), 1U);
  ASSERT_EQ(s.phase(), Phase::kDriving) << s.message();
  ASSERT_TRUE(s.goal().has_value());
  EXPECT_EQ(count_records(out, SessionRecordKind::kGoal), 1U);
  const link::Command* path = last_of(out, CommandKind::kWaypointPath);
  ASSERT_NE(path, nullptr);
  ASSERT_GE(path->waypoint_count, 1U);
  const core::Vec2 g = s.to_odometry().apply(*s.goal());
  EXPECT_NEAR(path->waypoints[path->waypoint_count - 1].x_m, g.x, 1e-9);
  EXPECT_NEAR(path->waypoints[path->waypoint_count - 1].y_m, g.y, 1e-9);
  // The goal is in the unexplored second room or the door towards it, and inside the building.
  EXPECT_GT(s.goal()->x, 3.0);
  EXPECT_LT(s.goal()->x, 8.0);
  EXPECT_GT(s.goal()->y, 0.0);
  EXPECT_LT(s.goal()->y, 3.0);
  EXPECT_FALSE(s.candidates().empty());
}

TEST(ExplorationSession, PathIsResentAndPassedWaypointsDropped) {
  Rig rig;
  ExplorationSession s(rig.params, rig.layout, rig.planner);
  Output out;
  first_view(rig, s, out);
  ASSERT_EQ(s.phase(), Phase::kDriving);
  const double t0 = rig.t;
  const link::Command first = *last_of(out, CommandKind::kWaypointPath);
  out.clear();
  s.on_tick(t0 + 0.5 * rig.params.resend_period_s, out);
  EXPECT_EQ(count_of(out, CommandKind::kWaypointPath), 0U);
  s.on_tick(t0 + 1.01 * rig.params.resend_period_s, out);
  ASSERT_EQ(count_of(out, CommandKind::kWaypointPath), 1U);
  EXPECT_EQ(last_of(out, CommandKind::kWaypointPath)->waypoint_count, first.waypoint_count);
  // The first goal is in the second room: the path turns at the door.
  ASSERT_GE(first.waypoint_count, 2U);
  const core::Vec2 corner{first.waypoints[0].x_m, first.waypoints[0].y_m};
  const core::Vec2 from = rig.status().odometry.translation();
  const core::Vec2 along = (1.0 / core::norm(corner - from)) * (corner - from);
  // Short of the corner by more than half the path clearance (the margin the
  // path keeps from the walls there), still on the leg: the corner stays the
  // first waypoint, so the robot turns there instead of cutting it.
  rig.drive_to_odometry(corner - 0.75 * rig.planner.path.clearance_m * along);
  s.on_status(t0 + 0.5, rig.status(), out);
  out.clear();
  s.on_tick(t0 + 0.9, out);
  const link::Command* near = last_of(out, CommandKind::kWaypointPath);
  ASSERT_NE(near, nullptr);
  EXPECT_EQ(near->waypoint_count, first.waypoint_count);
  EXPECT_NEAR(near->waypoints[0].x_m, corner.x, 1e-12);
  rig.drive_to_odometry(corner - 0.5 * rig.params.waypoint_pass_m * along);
  s.on_status(t0 + 1.0, rig.status(), out);
  out.clear();
  s.on_tick(t0 + 1.4, out);
  const link::Command* again = last_of(out, CommandKind::kWaypointPath);
  ASSERT_NE(again, nullptr);
  EXPECT_EQ(again->waypoint_count, first.waypoint_count - 1);
  EXPECT_NEAR(again->waypoints[0].x_m, first.waypoints[1].x_m, 1e-12);
}

TEST(ExplorationSession, AWaypointIsPassedNoEarlierThanHalfThePathClearance) {
  // Explorer and planner defaults agree, and a pass radius beyond half the
  // clearance is refused with both values named.
  const Rig rig;
  EXPECT_EQ(validate_with_path_clearance(rig.params, rig.planner.path.clearance_m), "");
  ExplorerParams wide = rig.params;
  wide.waypoint_pass_m = 0.15;
  const std::string e = validate_with_path_clearance(wide, 0.1);
  EXPECT_NE(e.find("waypoint_pass_m (0.150000 m)"), std::string::npos) << e;
  EXPECT_NE(e.find("(0.050000 m)"), std::string::npos) << e;
}

TEST(ExplorationSession, ArrivalStartsTheNextViewAndTheTransformFollowsTheDrift) {
  Rig rig;
  ExplorationSession s(rig.params, rig.layout, rig.planner);
  Output out;
  first_view(rig, s, out);
  ASSERT_EQ(s.phase(), Phase::kDriving);
  const link::Command path = *last_of(out, CommandKind::kWaypointPath);
  rig.drive_to_odometry({path.waypoints[path.waypoint_count - 1].x_m, path.waypoints[path.waypoint_count - 1].y_m});
  out.clear();
  s.on_status(rig.t, rig.status(link::RobotState::kIdle), out);
  EXPECT_EQ(s.phase(), Phase::kSensing);
  EXPECT_EQ(count_records(out, SessionRecordKind::kArrived), 1U);
  EXPECT_EQ(count_of(out, CommandKind::kView360), 1U);
  // The odometry drifts from here on: the alignment must find it, and the
  // next path must be sent in the drifted odometry frame.
  const core::Pose2 before = rig.truth;
  rig.drift = core::Pose2{0.05, -0.03, 0.01};
  rig.truth = before;
  rig.view(s, out);
  // F's frame is the world's here (the first view had no drift), so T
  // should be the drift: checked where the robot stands, and its angle.
  const core::Pose2 to = s.to_odometry();
  const core::Vec2 here = rig.truth.translation();
  EXPECT_NEAR(to.apply(here).x, rig.drift.apply(here).x, 0.03);
  EXPECT_NEAR(to.apply(here).y, rig.drift.apply(here).y, 0.03);
  EXPECT_NEAR(to.theta, rig.drift.theta, 0.02);
}

TEST(ExplorationSession, PlacesOnADriveAreKeptEveryRobotRadiusPlusClearance) {
  // Statuses every 4 cm along the first 1.5 m of the path: a place is kept
  // each time the path since the last one reaches r + c (0.35 m), where the
  // robot stood then: every 9th status, 0.36 m apart.
  Rig rig;
  ExplorationSession s(rig.params, rig.layout, rig.planner);
  Output out;
  first_view(rig, s, out);
  ASSERT_EQ(s.phase(), Phase::kDriving);
  const link::Command path = *last_of(out, CommandKind::kWaypointPath);
  const core::Vec2 from = rig.status().odometry.translation();
  s.on_status(rig.t, rig.status(), out);
  EXPECT_TRUE(s.driven_places().empty());
  const core::Vec2 to{path.waypoints[0].x_m, path.waypoints[0].y_m};
  const double leg = std::min(1.5, core::norm(to - from));
  ASSERT_GT(leg, 0.8);
  const core::Vec2 u = (1.0 / core::norm(to - from)) * (to - from);
  constexpr double kStatusStep = 0.04;
  for (int k = 1; kStatusStep * k <= leg; ++k) {
    rig.drive_to_odometry(from + (kStatusStep * k) * u);
    rig.t += 0.1;
    s.on_status(rig.t, rig.status(), out);
  }
  ASSERT_NEAR(rig.planner.path.robot_radius_m + rig.planner.path.clearance_m, 0.35, 1e-12);
  const double spacing = 9 * kStatusStep;
  const std::vector<core::Vec2> places = s.driven_places();
  ASSERT_EQ(places.size(), static_cast<std::size_t>(std::floor(leg / spacing)));
  const core::Pose2 back = s.to_odometry().inverse();
  for (std::size_t i = 0; i < places.size(); ++i) {
    SCOPED_TRACE(i);
    const core::Vec2 expected = back.apply(from + (static_cast<double>(i + 1) * spacing) * u);
    EXPECT_NEAR(places[i].x, expected.x, 1e-6);
    EXPECT_NEAR(places[i].y, expected.y, 1e-6);
  }
}

// The robot drives 1 m towards its goal and its odometry slips by 4 cm and
// 0.6 deg on the way. Each scan streamed while driving is aligned with the
// first view's walls and fused with odometry by their uncertainties: the
// transform to odometry follows the slip, and so does the path the robot
// is sent next (its goal where F has it).
TEST(ExplorationSession, TrackingWhileDrivingFollowsTheOdometrysSlip) {
  Rig rig;
  ExplorationSession s(rig.params, rig.layout, rig.planner);
  Output out;
  first_view(rig, s, out);
  ASSERT_EQ(s.phase(), Phase::kDriving);
  const core::Vec2 goal = *s.goal();
  const core::Pose2 before = s.to_odometry();
  EXPECT_NEAR(before.x, 0.0, 0.01);
  EXPECT_NEAR(before.theta, 0.0, 0.005);
  rig.truth = core::Pose2{2.8, 1.3, 0.3};
  rig.drift = core::Pose2{0.04, -0.01, 0.01};
  out.clear();
  rig.feed_model(s, 0, out);
  EXPECT_EQ(s.models_tracked(), 1U);
  EXPECT_TRUE(out.records.empty());     // nothing journaled: the layout is not changed
  EXPECT_EQ(s.model().views.size(), 4U);  // nor merged into
  const core::Pose2 once = s.to_odometry();
  // The first fix moves most of the way: the slip is 2 sigma of 1 m of odometry.
  EXPECT_LT(std::abs(once.x - rig.drift.x), 0.5 * std::abs(rig.drift.x));
  EXPECT_LT(std::abs(once.theta - rig.drift.theta), 0.5 * std::abs(rig.drift.theta));
  for (int k = 0; k < 4; ++k) rig.feed_model(s, 0, out);
  EXPECT_EQ(s.models_tracked(), 5U);
  const core::Pose2 to = s.to_odometry();
  const core::Vec2 here = rig.truth.translation();
  EXPECT_NEAR(to.apply(here).x, rig.drift.apply(here).x, 0.01);
  EXPECT_NEAR(to.apply(here).y, rig.drift.apply(here).y, 0.01);
  EXPECT_NEAR(to.theta, rig.drift.theta, 0.003);
  // The next resend carries the goal where F has it, in the slipped odometry frame.
  rig.t += 1.0;
  out.clear();
  s.on_tick(rig.t, out);
  const link::Command* path = last_of(out, CommandKind::kWaypointPath);
  ASSERT_NE(path, nullptr);
  const link::Waypoint& last = path->waypoints[path->waypoint_count - 1];
  EXPECT_NEAR(last.x_m, rig.drift.apply(goal).x, 0.02);
  EXPECT_NEAR(last.y_m, rig.drift.apply(goal).y, 0.02);
  EXPECT_GT(std::hypot(last.x_m - before.apply(goal).x, last.y_m - before.apply(goal).y), 0.03);
}

// The robot moves 0.1 m but its odometry jumps 0.3 m on the way: the scan
// aligns where the robot is, 0.3 m from a prior known to about 1 cm. That
// is far outside both uncertainties (as a wrong wall association is), so
// the gate leaves it out and the transform stays the view's.
TEST(ExplorationSession, TrackingLeavesOutAnAlignmentFarBeyondBothUncertainties) {
  Rig rig;
  ExplorationSession s(rig.params, rig.layout, rig.planner);
  Output out;
  first_view(rig, s, out);
  ASSERT_EQ(s.phase(), Phase::kDriving);
  const core::Pose2 before = s.to_odometry();
  rig.truth = core::Pose2{2.1, 1.5, 0.0};
  rig.drift = core::Pose2{0.3, 0.0, 0.0};
  rig.feed_model(s, 0, out);
  EXPECT_EQ(s.models_tracked(), 0U);
  EXPECT_EQ(s.models_gated(), 1U);
  EXPECT_DOUBLE_EQ(s.to_odometry().x, before.x);
  EXPECT_DOUBLE_EQ(s.to_odometry().theta, before.theta);
}

// With tracking off the robot is not asked to stream, and a streamed model
// while driving moves nothing: the transform stays the last view's.
TEST(ExplorationSession, WithoutTrackingAStreamedModelMovesNothing) {
  Rig rig;
  rig.params.track_while_driving = false;
  ExplorationSession s(rig.params, rig.layout, rig.planner);
  Output out;
  s.on_connected(0.0, out);
  ASSERT_NE(last_of(out, CommandKind::kSetContinuous), nullptr);
  EXPECT_FALSE(last_of(out, CommandKind::kSetContinuous)->continuous);
  out.clear();
  rig.view(s, out);
  ASSERT_EQ(s.phase(), Phase::kDriving);
  const core::Pose2 before = s.to_odometry();
  rig.truth = core::Pose2{2.8, 1.3, 0.3};
  rig.drift = core::Pose2{0.04, -0.01, 0.01};
  rig.feed_model(s, 0, out);
  EXPECT_EQ(s.models_streamed(), 1U);
  EXPECT_EQ(s.models_tracked(), 0U);
  EXPECT_DOUBLE_EQ(s.to_odometry().x, before.x);
  EXPECT_DOUBLE_EQ(s.to_odometry().theta, before.theta);
}

TEST(ExplorationSession, GoalTimeoutAndRobotStopFailTheGoal) {
  Rig rig;
  rig.params.goal_timeout_s = 10.0;
  ExplorationSession s(rig.params, rig.layout, rig.planner);
  Output out;
  first_view(rig, s, out);
  ASSERT_EQ(s.phase(), Phase::kDriving);
  const core::Vec2 g1 = *s.goal();
  out.clear();
  // The time allowed is the timeout plus twice the path's length at cruise speed (> 1 m here).
  s.on_tick(rig.t + 10.5, out);
  EXPECT_EQ(count_records(out, SessionRecordKind::kGoalFailed), 0U);
  out.clear();
  s.on_tick(rig.t + 10.5 + 2.0 * 20.0 / rig.params.cruise_speed_m_s, out);
  EXPECT_EQ(count_records(out, SessionRecordKind::kGoalFailed), 1U);
  EXPECT_EQ(count_of(out, CommandKind::kStop), 1U);
  ASSERT_EQ(s.failed_goals().size(), 1U);
  EXPECT_EQ(s.failed_goals()[0], g1);
  ASSERT_EQ(s.phase(), Phase::kDriving);
  const core::Vec2 g2 = *s.goal();
  EXPECT_GE(core::norm(g2 - g1), rig.planner.candidates.revisit_radius_m);
  // kStopped right after the path was sent is the previous motion's state: kept.
  const double t1 = rig.t + 10.5 + 2.0 * 20.0 / rig.params.cruise_speed_m_s;
  out.clear();
  s.on_status(t1 + 0.5, rig.status(link::RobotState::kStopped), out);
  EXPECT_EQ(count_records(out, SessionRecordKind::kGoalFailed), 0U);
  s.on_status(t1 + rig.params.stop_grace_s + 0.1, rig.status(link::RobotState::kStopped), out);
  EXPECT_EQ(count_records(out, SessionRecordKind::kGoalFailed), 1U);
  EXPECT_EQ(s.failed_goals().size(), 2U);
}

TEST(ExplorationSession, AProtectiveStopOnThePathIsFollowedByANewViewWhereTheRobotStands) {
  Rig rig;
  ExplorationSession s(rig.params, rig.layout, rig.planner);
  Output out;
  first_view(rig, s, out);
  ASSERT_EQ(s.phase(), Phase::kDriving);
  const core::Vec2 g1 = *s.goal();
  out.clear();
  StatusEvent held = rig.status(link::RobotState::kStopped);
  held.faults = link::fault::kProtectiveStop;
  s.on_status(rig.t + rig.params.stop_grace_s + 0.1, held, out);
  EXPECT_EQ(count_records(out, SessionRecordKind::kGoalFailed), 1U);
  ASSERT_EQ(s.failed_goals().size(), 1U);
  EXPECT_EQ(s.failed_goals()[0], g1);
  // Not a new plan on the same model: a 360 deg view from here first.
  EXPECT_EQ(s.phase(), Phase::kSensing);
  EXPECT_EQ(count_of(out, CommandKind::kView360), 1U);
  EXPECT_EQ(count_of(out, CommandKind::kWaypointPath), 0U);
  EXPECT_FALSE(s.goal().has_value());
  // If the robot does not turn under the stop (its release refused), the view times
  // out: that counts as a goal given up, and a plan follows instead of
  // sending the view again.
  out.clear();
  s.on_status(rig.t + rig.params.stop_grace_s + 0.2, held, out);
  s.on_tick(rig.t + rig.params.stop_grace_s + rig.params.view_timeout_s + 1.0, out);
  EXPECT_EQ(count_of(out, CommandKind::kView360), 0U);
  EXPECT_NE(s.phase(), Phase::kSensing);
  // Each such view counts towards max_failed_in_row: a wedged robot ends the run as stuck.
  for (std::uint32_t k = 2; k < rig.params.max_failed_in_row && !s.finished(); ++k) {
    const double t = rig.t + rig.params.stop_grace_s + rig.params.view_timeout_s * static_cast<double>(k + 1);
    if (s.phase() == Phase::kDriving) s.on_status(t, held, out);
    s.on_tick(t + rig.params.view_timeout_s + 1.0, out);
  }
  EXPECT_TRUE(s.finished());
  EXPECT_NE(s.stop_reason().find("stuck"), std::string::npos) << s.stop_reason();
}

TEST(ExplorationSession, ARobotBesideASmallObjectFirstMovesStraightAwayFromIt) {
  // A 0.1 m post whose near face is 0.27 m to the robot's left (within its
  // radius plus half the clearance, 0.30 m): the path starts with a move
  // away from the post's centre, to its radius plus the whole clearance.
  // With the post 0.6 m away the path starts where the robot stands.
  for (const double gap : {0.27, 0.6}) {
    SCOPED_TRACE(gap);
    Rig rig;
    rig.scene.box({1.95, 1.5 + gap}, {2.05, 1.6 + gap});
    ExplorationSession s(rig.params, rig.layout, rig.planner);
    Output out;
    first_view(rig, s, out);
    ASSERT_EQ(s.phase(), Phase::kDriving) << s.message();
    const std::vector<layout::SmallObject>& objects = s.model().small_objects.objects();
    ASSERT_EQ(objects.size(), 1U);
    const layout::SmallObject& post = objects.front();
    EXPECT_NEAR(post.centre.x, 2.0, 0.05);
    EXPECT_NEAR(post.centre.y, 1.55 + gap, 0.06);
    const link::Command path = *last_of(out, CommandKind::kWaypointPath);
    ASSERT_GE(path.waypoint_count, 2U);
    const core::Vec2 first = s.to_odometry().inverse().apply({path.waypoints[0].x_m, path.waypoints[0].y_m});
    const core::Vec2 robot{2.0, 1.5};
    if (gap < 0.3) {
      const double away = post.radius_m + rig.planner.path.robot_radius_m + rig.planner.path.clearance_m;
      EXPECT_NEAR(core::norm(first - post.centre), away, 1e-6);
      EXPECT_GT(core::dot(first - robot, robot - post.centre), 0.0) << "away from the post";
      EXPECT_NEAR(core::cross(first - robot, robot - post.centre), 0.0, 0.02 * core::norm(robot - post.centre));
    } else {
      EXPECT_GT(core::norm(first - robot), 0.5) << "the plan's own first corner";
    }
  }
}

TEST(ExplorationSession, PauseHoldsTheRobotAndResumeResendsThePath) {
  Rig rig;
  ExplorationSession s(rig.params, rig.layout, rig.planner);
  Output out;
  first_view(rig, s, out);
  ASSERT_EQ(s.phase(), Phase::kDriving);
  out.clear();
  s.on_request(rig.t, Request{7, RequestKind::kPause, {}, false}, out);
  ASSERT_EQ(out.answers.size(), 1U);
  EXPECT_TRUE(out.answers[0].accepted);
  EXPECT_EQ(out.answers[0].id, 7U);
  EXPECT_EQ(count_of(out, CommandKind::kStop), 1U);
  EXPECT_EQ(s.phase(), Phase::kPaused);
  out.clear();
  s.on_tick(rig.t + 100.0, out);  // no resend, no timeout while paused
  EXPECT_TRUE(out.commands.empty());
  EXPECT_TRUE(out.records.empty());
  s.on_request(rig.t + 100.0, Request{8, RequestKind::kResume, {}, false}, out);
  EXPECT_TRUE(out.answers.at(0).accepted);
  EXPECT_EQ(s.phase(), Phase::kDriving);
  EXPECT_EQ(count_of(out, CommandKind::kWaypointPath), 1U);
  out.clear();
  s.on_request(rig.t + 101.0, Request{9, RequestKind::kResume, {}, false}, out);
  EXPECT_FALSE(out.answers.at(0).accepted);
}

TEST(ExplorationSession, UserGoalOutsideTheSafeRegionIsRefused) {
  Rig rig;
  ExplorationSession s(rig.params, rig.layout, rig.planner);
  Output out;
  s.on_connected(0.0, out);
  out.clear();
  s.on_request(0.0, Request{1, RequestKind::kGoTo, {1.0, 1.0}, false}, out);
  EXPECT_FALSE(out.answers.at(0).accepted);  // no model yet
  rig.view(s, out);
  ASSERT_EQ(s.phase(), Phase::kDriving);
  for (const core::Vec2 q : {core::Vec2{20.0, 1.5}, core::Vec2{2.0, 0.1}, core::Vec2{4.0, 2.5}}) {
    out.clear();
    s.on_request(rig.t, Request{2, RequestKind::kGoTo, q, false}, out);
    ASSERT_EQ(out.answers.size(), 1U);
    EXPECT_FALSE(out.answers[0].accepted) << q.x << "," << q.y;
    EXPECT_NE(out.answers[0].message.find("outside"), std::string::npos) << out.answers[0].message;
    EXPECT_TRUE(out.commands.empty());
  }
  out.clear();
  s.on_request(rig.t, Request{3, RequestKind::kGoTo, {1.0, 1.0}, false}, out);
  ASSERT_TRUE(out.answers.at(0).accepted) << out.answers[0].message;
  ASSERT_TRUE(s.goal().has_value());
  EXPECT_EQ(*s.goal(), (core::Vec2{1.0, 1.0}));
  const link::Command* path = last_of(out, CommandKind::kWaypointPath);
  ASSERT_NE(path, nullptr);
  const core::Vec2 g = s.to_odometry().apply({1.0, 1.0});
  EXPECT_NEAR(path->waypoints[path->waypoint_count - 1].x_m, g.x, 1e-9);
  ASSERT_EQ(out.records.size(), 1U);
  EXPECT_TRUE(out.records[0].user);
}

TEST(ExplorationSession, ReconnectResendsAnIncompleteViewAndKeepsItsStops) {
  Rig rig;
  ExplorationSession s(rig.params, rig.layout, rig.planner);
  Output out;
  s.on_connected(0.0, out);
  rig.view(s, out, 2);
  const std::size_t merged = s.model().views.size();
  EXPECT_EQ(merged, 2U);
  out.clear();
  s.on_disconnected(rig.t, out);
  EXPECT_EQ(s.phase(), Phase::kWaitingForRobot);
  s.on_tick(rig.t + 100.0, out);
  EXPECT_TRUE(out.commands.empty());
  s.on_connected(rig.t + 100.0, out);
  EXPECT_EQ(count_of(out, CommandKind::kView360), 1U);
  EXPECT_EQ(s.phase(), Phase::kSensing);
  EXPECT_EQ(s.model().views.size(), merged);
  rig.view(s, out);  // the robot takes the whole view again
  EXPECT_EQ(s.views(), 1U);
  EXPECT_EQ(s.model().views.size(), merged + 4);
  ASSERT_EQ(s.phase(), Phase::kDriving);
  // Driving: the path goes out again at once on reconnect.
  out.clear();
  s.on_disconnected(rig.t, out);
  s.on_tick(rig.t + 1.0, out);
  EXPECT_TRUE(out.commands.empty());
  s.on_connected(rig.t + 5.0, out);
  EXPECT_EQ(count_of(out, CommandKind::kWaypointPath), 1U);
}

TEST(ExplorationSession, PlanNextIsRefusedDuringAViewAndReplansWhileDriving) {
  Rig rig;
  ExplorationSession s(rig.params, rig.layout, rig.planner);
  Output out;
  s.on_connected(0.0, out);
  rig.view(s, out, 2);
  out.clear();
  s.on_request(rig.t, Request{5, RequestKind::kPlanNext, {}, false}, out);
  ASSERT_EQ(out.answers.size(), 1U);
  EXPECT_FALSE(out.answers[0].accepted);
  EXPECT_TRUE(out.commands.empty());
  rig.view(s, out, 2, 3);
  ASSERT_EQ(s.phase(), Phase::kDriving);
  out.clear();
  s.on_request(rig.t + 1.0, Request{6, RequestKind::kPlanNext, {}, false}, out);
  ASSERT_EQ(out.answers.size(), 1U);
  EXPECT_TRUE(out.answers[0].accepted) << out.answers[0].message;
  EXPECT_EQ(count_records(out, SessionRecordKind::kGoal), 1U);
  EXPECT_EQ(count_of(out, CommandKind::kWaypointPath), 1U);
  EXPECT_EQ(s.phase(), Phase::kDriving);
}

TEST(ExplorationSession, AFaultHoldsPlanningAndRepeatedFailuresEndTheRun) {
  Rig rig;
  rig.params.max_failed_in_row = 3;
  ExplorationSession s(rig.params, rig.layout, rig.planner);
  Output out;
  first_view(rig, s, out);
  ASSERT_EQ(s.phase(), Phase::kDriving);
  out.clear();
  const double t1 = rig.t + rig.params.stop_grace_s + 0.1;
  s.on_status(t1, rig.status(link::RobotState::kFault), out);
  EXPECT_EQ(count_records(out, SessionRecordKind::kGoalFailed), 1U);
  EXPECT_EQ(s.phase(), Phase::kPlanning);  // no new goal while the robot is faulted
  EXPECT_EQ(count_of(out, CommandKind::kWaypointPath), 0U);
  s.on_status(t1 + 1.0, rig.status(link::RobotState::kFault), out);
  EXPECT_EQ(count_of(out, CommandKind::kWaypointPath), 0U);
  s.on_status(t1 + 2.0, rig.status(link::RobotState::kIdle), out);
  ASSERT_EQ(s.phase(), Phase::kDriving);
  EXPECT_EQ(count_of(out, CommandKind::kWaypointPath), 1U);
  // Two more goals given up in a row: the run ends, the robot is stopped.
  double t = t1 + 2.0;
  for (int k = 0; k < 2 && s.phase() == Phase::kDriving; ++k) {
    t += 1000.0;
    s.on_tick(t, out);
  }
  EXPECT_EQ(s.phase(), Phase::kComplete);
  EXPECT_NE(s.stop_reason().find("stuck"), std::string::npos) << s.stop_reason();
  EXPECT_EQ(out.commands.back().kind, CommandKind::kStop);
}

TEST(ExplorationSession, MaxViewsCompletesAndStopsTheRobot) {
  Rig rig;
  rig.params.max_views = 1;
  ExplorationSession s(rig.params, rig.layout, rig.planner);
  Output out;
  first_view(rig, s, out);
  EXPECT_EQ(s.phase(), Phase::kComplete);
  EXPECT_TRUE(s.finished());
  EXPECT_EQ(s.stop_reason(), "max-views");
  ASSERT_FALSE(out.commands.empty());
  EXPECT_EQ(out.commands.back().kind, CommandKind::kStop);
  EXPECT_EQ(count_records(out, SessionRecordKind::kComplete), 1U);
  out.clear();
  s.on_request(rig.t, Request{1, RequestKind::kPlanNext, {}, false}, out);
  EXPECT_FALSE(out.answers.at(0).accepted);
}

TEST(ExplorationSession, ContinuousModeStreamsForDisplayOnly) {
  Rig rig;
  ExplorationSession s(rig.params, rig.layout, rig.planner);
  Output out;
  s.on_connected(0.0, out);
  out.clear();
  s.on_request(0.0, Request{4, RequestKind::kContinuous, {}, true}, out);
  EXPECT_TRUE(out.answers.at(0).accepted);
  ASSERT_EQ(out.commands.size(), 2U);
  EXPECT_EQ(out.commands[0].kind, CommandKind::kSetContinuous);
  EXPECT_TRUE(out.commands[0].continuous);
  EXPECT_EQ(out.commands[1].kind, CommandKind::kSetSpeedMode);
  EXPECT_EQ(out.commands[1].scans_per_s, 5U);
  out.clear();
  rig.feed_model(s, 0, out);
  rig.feed_model(s, 0, out);
  EXPECT_TRUE(s.model().views.empty());
  EXPECT_TRUE(out.records.empty());
  EXPECT_EQ(s.models_streamed(), 2U);
  EXPECT_FALSE(s.stream_model().empty());
  // A reconnect restores continuous mode on the robot.
  s.on_disconnected(1.0, out);
  s.on_connected(2.0, out);
  ASSERT_NE(last_of(out, CommandKind::kSetContinuous), nullptr);
  EXPECT_TRUE(last_of(out, CommandKind::kSetContinuous)->continuous);
}

std::string json_of(const layout::LayoutModel& m) {
  std::ostringstream o;
  layout::write_model_json(m, o);
  return o.str();
}

// b, replayed from the journal, holds what a held: the model, the views,
// the pose graph (edges and poses, exactly) and the transform to odometry.
void expect_replayed_alike(const ExplorationSession& a, const ExplorationSession& b) {
  EXPECT_EQ(json_of(b.model()), json_of(a.model()));
  EXPECT_EQ(b.views(), a.views());
  EXPECT_EQ(b.visited().size(), a.visited().size());
  EXPECT_EQ(b.optimisations(), a.optimisations());
  ASSERT_EQ(b.graph().nodes(), a.graph().nodes());
  EXPECT_EQ(b.graph().edges().size(), a.graph().edges().size());
  for (std::size_t i = 0; i < a.graph().nodes(); ++i) {
    EXPECT_DOUBLE_EQ(b.graph().poses()[i].x, a.graph().poses()[i].x) << "node " << i;
    EXPECT_DOUBLE_EQ(b.graph().poses()[i].y, a.graph().poses()[i].y) << "node " << i;
    EXPECT_DOUBLE_EQ(b.graph().poses()[i].theta, a.graph().poses()[i].theta) << "node " << i;
  }
  EXPECT_NEAR(b.to_odometry().x, a.to_odometry().x, 1e-12);
  EXPECT_NEAR(b.to_odometry().theta, a.to_odometry().theta, 1e-12);
}

TEST(ExplorationSession, ReplayRebuildsTheSameModelAndResumes) {
  Rig rig;
  ExplorationSession a(rig.params, rig.layout, rig.planner);
  Output out;
  first_view(rig, a, out);
  ASSERT_EQ(a.phase(), Phase::kDriving);
  arrive(rig, a, out);
  rig.drift = core::Pose2{0.1, 0.05, -0.02};
  rig.view(a, out, 2);  // killed in the middle of the second view
  ASSERT_EQ(a.phase(), Phase::kSensing);

  ExplorationSession b(rig.params, rig.layout, rig.planner);
  rig.replay(b);
  const std::size_t records = rig.journal.size();
  EXPECT_GT(records, 6U);
  expect_replayed_alike(a, b);
  // On connecting, the restored session resumes the incomplete view.
  Output ob;
  b.on_connected(0.0, ob);
  EXPECT_EQ(b.phase(), Phase::kSensing);
  EXPECT_EQ(count_of(ob, CommandKind::kView360), 1U);
}

TEST(ExplorationSession, AnOptimisedPoseGraphReplaysToTheSamePoses) {
  Rig rig;
  ExplorationSession a(rig.params, rig.layout, rig.planner);
  Output out;
  first_view(rig, a, out);
  ASSERT_EQ(a.phase(), Phase::kDriving);
  arrive(rig, a, out);
  rig.drift = core::Pose2{0.08, -0.04, 0.015};
  rig.view(a, out);  // the second view overlaps the first: loops close, the graph is optimised
  ASSERT_GT(a.graph().loop_edges(), 0U);
  ASSERT_GE(a.optimisations(), 1U);
  ASSERT_EQ(count_records(out, SessionRecordKind::kGraph), 1U);
  // Killed here and restarted on the journal: the same poses, the same model.
  ExplorationSession b(rig.params, rig.layout, rig.planner);
  rig.replay(b);
  expect_replayed_alike(a, b);
}

TEST(ExplorationSession, ReplayedGoalGetsItsPathFromTheRobotsPosition) {
  Rig rig;
  ExplorationSession a(rig.params, rig.layout, rig.planner);
  Output out;
  first_view(rig, a, out);
  ASSERT_EQ(a.phase(), Phase::kDriving);
  ExplorationSession b(rig.params, rig.layout, rig.planner);
  rig.replay(b);
  Output ob;
  b.on_connected(0.0, ob);
  EXPECT_EQ(b.phase(), Phase::kDriving);
  EXPECT_EQ(count_of(ob, CommandKind::kWaypointPath), 0U);  // it waits for the robot's position
  ASSERT_TRUE(b.goal().has_value());
  EXPECT_EQ(*b.goal(), *a.goal());
  b.on_status(0.1, rig.status(link::RobotState::kIdle), ob);
  const link::Command* p = last_of(ob, CommandKind::kWaypointPath);
  ASSERT_NE(p, nullptr);
  const core::Vec2 g = b.to_odometry().apply(*b.goal());
  EXPECT_NEAR(p->waypoints[p->waypoint_count - 1].x_m, g.x, 1e-9);
}

TEST(SessionRecord, RoundTripsAndRejectsBadBytes) {
  SessionRecord r;
  r.kind = SessionRecordKind::kModel;
  r.model_seq = 42;
  r.view_stop = 3;
  r.estimate = core::Pose2{1.25, -2.5, 0.125};
  r.merged = true;
  r.reliable = false;
  std::string error;
  const auto bytes = encode_session_record(r);
  const auto back = decode_session_record(bytes, error);
  ASSERT_TRUE(back.has_value()) << error;
  EXPECT_EQ(back->model_seq, 42U);
  EXPECT_EQ(back->view_stop, 3U);
  EXPECT_NEAR(back->estimate.x, 1.25, 1e-15);
  EXPECT_NEAR(back->estimate.theta, 0.125, 1e-15);
  EXPECT_TRUE(back->merged);
  EXPECT_FALSE(back->reliable);
  SessionRecord v;
  v.kind = SessionRecordKind::kViewDone;
  v.point = {3.5, 1.0};
  v.views = 5;
  v.path_m = 12.5;
  const auto vb = decode_session_record(encode_session_record(v), error);
  ASSERT_TRUE(vb.has_value()) << error;
  EXPECT_EQ(vb->views, 5U);
  EXPECT_NEAR(vb->path_m, 12.5, 1e-12);
  EXPECT_NEAR(vb->point.x, 3.5, 1e-12);
  // A model record with its pose graph edges, and a graph record.
  r.edges.push_back(posegraph::Edge{2, 7, core::Pose2{0.5, -0.25, 0.125}, Eigen::Matrix3d::Identity(), posegraph::EdgeKind::kLoop});
  r.edges.back().information(0, 1) = r.edges.back().information(1, 0) = 0.375;
  r.edges.back().information(2, 2) = 1e4;
  const auto re = decode_session_record(encode_session_record(r), error);
  ASSERT_TRUE(re.has_value()) << error;
  ASSERT_EQ(re->edges.size(), 1U);
  EXPECT_EQ(re->edges[0].from, 2U);
  EXPECT_EQ(re->edges[0].to, 7U);
  EXPECT_EQ(re->edges[0].kind, posegraph::EdgeKind::kLoop);
  EXPECT_DOUBLE_EQ(re->edges[0].measurement.y, -0.25);
  EXPECT_DOUBLE_EQ(re->edges[0].information(1, 0), 0.375);
  EXPECT_DOUBLE_EQ(re->edges[0].information(2, 2), 1e4);
  SessionRecord g;
  g.kind = SessionRecordKind::kGraph;
  g.poses = {core::Pose2{0.0, 0.0, 0.0}, core::Pose2{1.0 / 3.0, -2.0, 3.0}};
  g.count = 4;
  g.shift_m = 0.02;
  const auto gb = decode_session_record(encode_session_record(g), error);
  ASSERT_TRUE(gb.has_value()) << error;
  ASSERT_EQ(gb->poses.size(), 2U);
  EXPECT_DOUBLE_EQ(gb->poses[1].x, 1.0 / 3.0);  // exactly: a replay must give the same poses
  EXPECT_EQ(gb->count, 4U);
  const std::string bad_edge = "{\"kind\":\"model\",\"model_seq\":1,\"view_stop\":1,\"estimate\":[0,0,0],"
                               "\"merged\":true,\"reliable\":true,\"edges\":[{\"from\":0,\"to\":1,\"kind\":\"wormhole\"}]}";
  EXPECT_FALSE(
      decode_session_record(std::span(reinterpret_cast<const std::uint8_t*>(bad_edge.data()), bad_edge.size()), error));
  const std::string junk = "{\"kind\":\"model\",\"model_seq\":1}";
  EXPECT_FALSE(decode_session_record(std::span(reinterpret_cast<const std::uint8_t*>(junk.data()), junk.size()), error));
  EXPECT_NE(error.find("missing"), std::string::npos);
  const std::string other = "not json";
  EXPECT_FALSE(decode_session_record(std::span(reinterpret_cast<const std::uint8_t*>(other.data()), other.size()), error));
}

}  // namespace
}  // namespace nbvscout::explorer
