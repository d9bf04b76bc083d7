// The path follower on a unicycle integrated here, with no drives: it must
// reach each waypoint and rotation target, and refuse bad paths.
#include "onboard/base/path_follower.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "onboard/base/velocity_limiter.hpp"

namespace nbvscout::base {
namespace {

struct Unicycle {
  core::Pose2 pose;
  void step(Twist2D t, double dt) {
    pose.x += t.v * std::cos(pose.theta + t.w * dt / 2) * dt;
    pose.y += t.v * std::sin(pose.theta + t.w * dt / 2) * dt;
    pose.theta += t.w * dt;
  }
};

// Runs follower + limiter at 50 Hz until done; returns the steps taken.
int run(PathFollower& f, VelocityLimiter& l, Unicycle& u, int max_steps = 5000) {
  int steps = 0;
  while (steps < max_steps && (f.active() || !l.stopped())) {
    u.step(l.apply(f.update(u.pose), 0.02), 0.02);
    ++steps;
  }
  return steps;
}

TEST(PathFollower, DrivesAnLShapedPathAndEndsAtTheFinalHeading) {
  const BaseConfig c;
  PathFollower f;
  f.configure(c);
  VelocityLimiter l;
  l.configure(c);
  Unicycle u;
  const std::vector<Waypoint> path{{1.0, 0.0}, {1.0, 0.5}};
  ASSERT_EQ(f.follow(path, std::numbers::pi, u.pose), PathFollower::LoadResult::kOk);
  EXPECT_EQ(f.phase(), PathFollower::Phase::kRotating);
  const int steps = run(f, l, u);
  EXPECT_LT(steps, 5000);
  EXPECT_EQ(f.phase(), PathFollower::Phase::kDone);
  EXPECT_NEAR(u.pose.x, 1.0, 0.02);
  EXPECT_NEAR(u.pose.y, 0.5, 0.02);
  EXPECT_NEAR(core::wrap_angle(u.pose.theta - std::numbers::pi), 0.0, 0.03);
}

TEST(PathFollower, CorrectsCrossTrackError) {
  const BaseConfig c;
  PathFollower f;
  f.configure(c);
  VelocityLimiter l;
  l.configure(c);
  Unicycle u;
  u.pose = {0.0, 0.05, 0.0};  // 5 cm left of the line to (2, 0) from (0, 0)
  const std::vector<Waypoint> path{{0.0, 0.0}, {2.0, 0.0}};
  ASSERT_EQ(f.follow(path, std::nullopt, u.pose), PathFollower::LoadResult::kOk);
  (void)run(f, l, u);
  EXPECT_NEAR(u.pose.x, 2.0, 0.02);
  EXPECT_NEAR(u.pose.y, 0.0, 0.02);
}

TEST(PathFollower, RotationsBeyondHalfATurn) {
  const BaseConfig c;
  PathFollower f;
  f.configure(c);
  VelocityLimiter l;
  l.configure(c);
  Unicycle u;
  ASSERT_EQ(f.rotate_by(2 * std::numbers::pi, u.pose), PathFollower::LoadResult::kOk);
  (void)run(f, l, u);
  EXPECT_NEAR(u.pose.theta, 2 * std::numbers::pi, 0.03);
  ASSERT_EQ(f.rotate_by(-std::numbers::pi / 2, u.pose), PathFollower::LoadResult::kOk);
  (void)run(f, l, u);
  EXPECT_NEAR(u.pose.theta, 1.5 * std::numbers::pi, 0.03);
  EXPECT_NEAR(u.pose.x, 0.0, 1e-9);
}

TEST(PathFollower, CruisesAtEachSegmentsSpeedCappedByTheConfiguredCruise) {
  BaseConfig c;
  c.follower.cruise_speed_mps = 0.4;
  PathFollower f;
  f.configure(c);
  // Two 3 m segments along x: the first asks 0.2 m/s, the second 0.9 m/s
  // (above the cap: 0.4); the speed in the middle of each is that cruise.
  const std::vector<Waypoint> path{{3.0, 0.0, 0.2}, {6.0, 0.0, 0.9}};
  core::Pose2 pose{0.0, 0.0, 0.0};
  ASSERT_EQ(f.follow(path, std::nullopt, pose), PathFollower::LoadResult::kOk);
  (void)f.update(pose);  // aligned: the first update starts the segment
  pose.x = 1.5;
  EXPECT_NEAR(f.update(pose).v, 0.2, 1e-9);
  pose.x = 3.0;
  (void)f.update(pose);  // the first waypoint reached
  (void)f.update(pose);
  pose.x = 4.5;
  EXPECT_NEAR(f.update(pose).v, 0.4, 1e-9);
  // No speed on the waypoint: the configured cruise.
  const std::vector<Waypoint> plain{{9.0, 0.0}};
  ASSERT_EQ(f.follow(plain, std::nullopt, pose), PathFollower::LoadResult::kOk);
  (void)f.update(pose);
  pose.x = 6.0;
  EXPECT_NEAR(f.update(pose).v, 0.4, 1e-9);
}

TEST(PathFollower, RefusesBadPaths) {
  const BaseConfig c;
  PathFollower f;
  f.configure(c);
  EXPECT_EQ(f.follow({}, std::nullopt, {}), PathFollower::LoadResult::kEmpty);
  std::vector<Waypoint> long_path(PathFollower::kMaxWaypoints + 1);
  EXPECT_EQ(f.follow(long_path, std::nullopt, {}), PathFollower::LoadResult::kTooLong);
  const std::vector<Waypoint> nan_path{{1.0, std::nan("")}};
  EXPECT_EQ(f.follow(nan_path, std::nullopt, {}), PathFollower::LoadResult::kNotFinite);
  EXPECT_EQ(f.rotate_by(INFINITY, {}), PathFollower::LoadResult::kNotFinite);
  EXPECT_FALSE(f.active());
}

}  // namespace
}  // namespace nbvscout::base
