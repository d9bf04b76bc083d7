// Small building blocks: the relative pose error, the segment grid,
// the least-squares line solver and its information.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <set>
#include <vector>

#include "core/pose2.hpp"
#include "core/vec2.hpp"
#include "offboard/layout/line_pose_solver.hpp"
#include "offboard/layout/relative_pose_error.hpp"
#include "offboard/layout/segment_grid.hpp"

namespace nbvscout::layout {
namespace {

TEST(RelativePoseError, ZeroForTheSameMotionInAnotherFrame) {
  std::vector<core::Pose2> truth;
  for (int i = 0; i < 6; ++i) truth.push_back(core::Pose2{0.5 * i, 0.1 * i * i, 0.2 * i});
  std::vector<core::Pose2> other;
  const core::Pose2 frame{3.0, -1.0, 1.2};
  for (const core::Pose2& p : truth) other.push_back(frame.compose(p));
  const RelativePoseError e = relative_pose_error(other, truth);
  EXPECT_EQ(e.translation_m.count, 5U);
  EXPECT_NEAR(e.translation_m.max, 0.0, 1e-12);
  EXPECT_NEAR(e.rotation_rad.max, 0.0, 1e-12);
}

TEST(RelativePoseError, KnownPerStepErrors) {
  // Truth moves 1 m forward per step; the estimate moves 1.02 m and turns 1 deg per step.
  std::vector<core::Pose2> truth;
  std::vector<core::Pose2> est;
  core::Pose2 t;
  core::Pose2 x;
  for (int i = 0; i < 5; ++i) {
    truth.push_back(t);
    est.push_back(x);
    t = t.compose(core::Pose2{1.0, 0.0, 0.0});
    x = x.compose(core::Pose2{1.02, 0.0, std::numbers::pi / 180.0});
  }
  const RelativePoseError e = relative_pose_error(est, truth);
  EXPECT_NEAR(e.translation_m.median, 0.02, 1e-12);
  EXPECT_NEAR(e.rotation_rad.median, std::numbers::pi / 180.0, 1e-12);
}

TEST(ErrorStats, MedianAndNearestRankPercentile) {
  std::vector<double> v;
  for (int i = 1; i <= 20; ++i) v.push_back(i);
  const ErrorStats s = error_stats(v);
  EXPECT_DOUBLE_EQ(s.median, 10.5);
  EXPECT_DOUBLE_EQ(s.p95, 19.0);
  EXPECT_DOUBLE_EQ(s.max, 20.0);
  EXPECT_DOUBLE_EQ(s.mean, 10.5);
  EXPECT_EQ(error_stats({}).count, 0U);
}

TEST(SegmentGrid, FindsEverySegmentMeetingTheBoxOnceAndNoFarOne) {
  std::vector<core::Vec2> a;
  std::vector<core::Vec2> b;
  for (int i = 0; i < 40; ++i) {
    a.push_back(core::Vec2{0.37 * i, 0.1 * i});
    b.push_back(core::Vec2{0.37 * i + 2.5, 0.1 * i - 1.0});  // crossing several cells
  }
  SegmentGrid grid(0.5);
  grid.build(a, b);
  const core::Vec2 lo{3.0, -0.5};
  const core::Vec2 hi{4.0, 0.5};
  std::multiset<std::size_t> found;
  grid.query(lo, hi, [&](std::size_t i) { found.insert(i); });
  const auto meets = [&](std::size_t i, double pad) {
    return std::max(a[i].x, b[i].x) >= lo.x - pad && std::min(a[i].x, b[i].x) <= hi.x + pad &&
           std::max(a[i].y, b[i].y) >= lo.y - pad && std::min(a[i].y, b[i].y) <= hi.y + pad;
  };
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (meets(i, 0.0)) {
      EXPECT_EQ(found.count(i), 1U) << i;  // every one meeting the box, once
    }
    if (!meets(i, 0.5)) {
      EXPECT_EQ(found.count(i), 0U) << i;  // none beyond a cell of it
    }
    EXPECT_LE(found.count(i), 1U);
  }
  grid.build({}, {});
  std::size_t none = 0;
  grid.query(lo, hi, [&](std::size_t) { ++none; });
  EXPECT_EQ(none, 0U);
}

TEST(LinePoseSolver, RecoversAPoseFromPointsOnLinesAndSeesCorridors) {
  const core::Pose2 truth{0.3, -0.2, 0.1};
  // World lines: x = 2 (normal -x, facing the origin), y = 1.5 and y = -1.5.
  struct Line {
    core::Vec2 n;
    double c;
  };
  const std::vector<Line> room{{{-1.0, 0.0}, -2.0}, {{0.0, -1.0}, -1.5}, {{0.0, 1.0}, -1.5}};
  std::vector<std::pair<core::Vec2, Line>> obs;
  for (const Line& l : room) {
    for (double s = -1.0; s <= 1.0; s += 0.25) {
      const core::Vec2 on = l.n.x != 0.0 ? core::Vec2{l.c / l.n.x, s} : core::Vec2{s, l.c / l.n.y};
      obs.emplace_back(truth.inverse().apply(on), l);
    }
  }
  core::Pose2 pose{0.0, 0.0, 0.0};
  LinePoseSolver solver;
  for (int it = 0; it < 5; ++it) {
    solver.reset(pose);
    for (const auto& [p, l] : obs) solver.add(p, l.n, l.c, 1.0);
    const std::optional<core::Pose2> next = solver.solve();
    ASSERT_TRUE(next);
    pose = *next;
  }
  EXPECT_NEAR(pose.x, truth.x, 1e-9);
  EXPECT_NEAR(pose.y, truth.y, 1e-9);
  EXPECT_NEAR(pose.theta, truth.theta, 1e-9);
  EXPECT_GT(solver.information().weak, 1.0);
  // Only the two corridor walls: x along them is unobservable.
  solver.reset(pose);
  for (const auto& [p, l] : obs) {
    if (l.n.x == 0.0) solver.add(p, l.n, l.c, 1.0);
  }
  const TranslationInformation info = solver.information();
  EXPECT_NEAR(info.weak, 0.0, 1e-9);
  EXPECT_NEAR(std::abs(info.weak_direction.x), 1.0, 1e-9);
  const std::optional<core::Pose2> pinned = solver.solve(core::Vec2{1.0, 0.0}, 0.25);
  ASSERT_TRUE(pinned);
  EXPECT_NEAR(pinned->x, 0.25, 1e-6);
  EXPECT_NEAR(pinned->y, truth.y, 1e-9);
}

}  // namespace
}  // namespace nbvscout::layout
