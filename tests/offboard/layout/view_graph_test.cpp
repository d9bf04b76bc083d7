// The pose graph of the views on hand-made scenes: the alignment's
// information (none along a corridor), the edges a view adds, loop closures
// in a room walked around (and a loop that disagrees with the graph beyond
// the drift its path allows, left out), the optimisation and re-merge, and a replay from
// the journaled edges and poses that rebuilds the same model.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>
#include <vector>

#include "offboard/layout/layout_builder.hpp"
#include "tests/support/scene.hpp"

namespace nbvscout::layout {
namespace {

using test::Scene;

Scene room() { return test::room_with_features(); }
Scene corridor() { return test::long_corridor(); }

StepReport second_view(const Scene& scene, const core::Pose2& b, const core::Pose2& prior) {
  LayoutParams params;
  std::mt19937 rng(3);
  test::ScanSpec spec;
  spec.noise_sigma_m = 0.01;
  LayoutBuilder builder(params);
  (void)builder.add_at(test::local_model(scene, core::Pose2{}, params, spec, &rng), core::Pose2{}, false);
  return builder.add_at(test::local_model(scene, b, params, spec, &rng), prior, true);
}

TEST(ViewGraph, CorridorAlignmentCarriesNoInformationAlongTheCorridor) {
  const core::Pose2 b{0.7, 0.1, 0.02};
  const StepReport r = second_view(corridor(), b, core::Pose2{b.x + 0.15, b.y - 0.05, b.theta + 2.0 * kDegree});
  ASSERT_TRUE(r.alignment.reliable) << r.alignment.reason;
  ASSERT_TRUE(r.alignment.parallel);
  const Eigen::Matrix3d& info = r.alignment.information;
  // Across: tens of matched metres, each known to 5 cm.
  EXPECT_GT(info(1, 1), 1.0 / (0.02 * 0.02));
  // Along: the translation's information with the rotation eliminated (its
  // Schur complement) has a null direction, along the walls.
  const Eigen::Matrix2d s = info.topLeftCorner<2, 2>() - info.topRightCorner<2, 1>() * info.bottomLeftCorner<1, 2>() / info(2, 2);
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eig(s);
  EXPECT_LT(eig.eigenvalues()(0), 1e-9 * eig.eigenvalues()(1));
  EXPECT_GT(std::abs(eig.eigenvectors()(0, 0)), 0.999);
  // The view's edges: odometry and alignment, from view 0.
  ASSERT_EQ(r.edges.size(), 2U);
  EXPECT_EQ(r.edges[0].kind, posegraph::EdgeKind::kOdometry);
  EXPECT_EQ(r.edges[1].kind, posegraph::EdgeKind::kAlignment);
  EXPECT_EQ(r.edges[1].from, 0U);
  EXPECT_EQ(r.edges[1].to, 1U);
  EXPECT_NEAR(r.edges[1].measurement.y, r.alignment.pose.y, 1e-9);
}

// Tracking between views (LayoutBuilder::align_only, move_estimate): a
// scan aligned while driving moves the estimate the next prior starts from,
// and leaves the layout alone; the next view's odometry edge is still the
// odometry driven (0.5 m and 0.1 rad here), not the tracked correction.
TEST(ViewGraph, TrackingMovesTheEstimateAndTheOdometryEdgeStaysOdometry) {
  LayoutParams params;
  std::mt19937 rng(3);
  test::ScanSpec spec;
  spec.noise_sigma_m = 0.01;
  LayoutBuilder builder(params);
  (void)builder.add_at(test::local_model(room(), core::Pose2{}, params, spec, &rng), core::Pose2{}, false);
  const core::Pose2 mid{0.3, 0.1, 0.05};     // the truth while driving
  const core::Pose2 slipped{0.36, 0.08, 0.07};  // odometry's prior there
  const AlignmentResult a = builder.align_only(test::local_model(room(), mid, params, spec, &rng), slipped);
  ASSERT_TRUE(a.reliable) << a.reason;
  EXPECT_NEAR(a.pose.x, mid.x, 0.02);
  EXPECT_NEAR(a.pose.y, mid.y, 0.02);
  EXPECT_NEAR(a.pose.theta, mid.theta, 0.01);
  EXPECT_EQ(builder.model().views.size(), 1U);
  EXPECT_EQ(builder.model().path.size(), 1U);
  builder.move_estimate(slipped, a.pose);
  EXPECT_DOUBLE_EQ(builder.estimate().x, a.pose.x);
  // Odometry from the tracked scan to the next view: 0.2 m on, 0.05 rad more.
  const core::Pose2 step{0.2, 0.0, 0.05};
  const core::Pose2 b = mid.compose(step);
  const StepReport r = builder.add_at(test::local_model(room(), b, params, spec, &rng), a.pose.compose(step), true);
  ASSERT_TRUE(r.alignment.reliable) << r.alignment.reason;
  EXPECT_NEAR(r.alignment.pose.x, b.x, 0.02);
  ASSERT_FALSE(r.edges.empty());
  ASSERT_EQ(r.edges[0].kind, posegraph::EdgeKind::kOdometry);
  const core::Pose2 driven = slipped.compose(step);  // what odometry says from the first view
  EXPECT_NEAR(r.edges[0].measurement.x, driven.x, 1e-9);
  EXPECT_NEAR(r.edges[0].measurement.y, driven.y, 1e-9);
  EXPECT_NEAR(r.edges[0].measurement.theta, driven.theta, 1e-9);
}

TEST(ViewGraph, ConstrainedAlignmentInformationIsFullRank) {
  const core::Pose2 b{0.8, 0.3, 0.35};
  const StepReport r = second_view(room(), b, core::Pose2{b.x + 0.2, b.y - 0.1, b.theta - 5.0 * kDegree});
  ASSERT_TRUE(r.alignment.reliable) << r.alignment.reason;
  ASSERT_FALSE(r.alignment.parallel);
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eig(r.alignment.information.topLeftCorner<2, 2>());
  // Every direction known at least as well as one matched metre knows it (5 cm).
  EXPECT_GT(eig.eigenvalues()(0), 1.0 / (0.05 * 0.05));
  EXPECT_GT(r.alignment.information(2, 2), 0.0);
}

// Twelve views walked around the room's pillar, each step's odometry 6%
// long and 2 deg left; the walk ends where it began.
struct Walk {
  std::vector<core::Pose2> truth;
  std::vector<LocalModel> models;
  std::vector<core::Pose2> odometry;
};

Walk walk_around(const LayoutParams& params) {
  Walk w;
  std::mt19937 rng(11);
  test::ScanSpec spec;
  spec.noise_sigma_m = 0.01;
  const Scene scene = room();
  for (int k = 0; k < 12; ++k) {
    const double a = 2.0 * std::numbers::pi * k / 12.0;
    w.truth.push_back(core::Pose2{1.3 + 2.2 * std::cos(a), 0.5 + 1.4 * std::sin(a), a + 0.5 * std::numbers::pi});
  }
  core::Pose2 odo = w.truth[0];
  w.odometry.push_back(odo);
  for (std::size_t k = 1; k < w.truth.size(); ++k) {
    const core::Pose2 step = w.truth[k - 1].between(w.truth[k]);
    odo = odo.compose(core::Pose2{1.06 * step.x, 1.06 * step.y, step.theta + 2.0 * kDegree});
    w.odometry.push_back(odo);
  }
  for (const core::Pose2& t : w.truth) w.models.push_back(test::local_model(scene, t, params, spec, &rng));
  return w;
}

double worst_view_error_m(const LayoutModel& model, const Walk& w) {
  double worst = 0.0;
  for (const MergedView& v : model.views) {
    worst = std::max(worst, norm(v.pose.translation() - w.truth[v.step].translation()));
  }
  return worst;
}

TEST(ViewGraph, WalkAroundThePillarClosesLoopsAndTheOptimisedViewsAreTrue) {
  LayoutParams params;
  const Walk w = walk_around(params);
  LayoutBuilder builder(params);
  std::size_t loops = 0;
  for (std::size_t k = 0; k < w.models.size(); ++k) {
    const StepReport r = builder.add(w.models[k], w.odometry[k]);
    ASSERT_TRUE(r.merged) << "view " << k;
    loops += r.loops;
    for (const posegraph::Edge& e : r.edges) {
      if (e.kind != posegraph::EdgeKind::kLoop) continue;
      // A loop edge measures what the truth says, to the aligner's accuracy.
      const core::Pose2 truth = w.truth[e.from].between(w.truth[e.to]);
      EXPECT_NEAR(e.measurement.x, truth.x, 0.05) << e.from << " -> " << e.to;
      EXPECT_NEAR(e.measurement.y, truth.y, 0.05) << e.from << " -> " << e.to;
    }
  }
  EXPECT_GT(loops, 0U);
  EXPECT_TRUE(builder.optimisation_due());
  const GraphReport g = builder.optimise(true);
  ASSERT_TRUE(g.solve.ok) << g.solve.message;
  EXPECT_FALSE(builder.optimisation_due());
  EXPECT_TRUE(g.remerged);
  EXPECT_EQ(g.nodes, 12U);
  EXPECT_EQ(g.loops, loops);
  EXPECT_LT(worst_view_error_m(builder.model(), w), 0.03);
  // The path follows the views, and F is rebuilt with every view in it.
  EXPECT_NEAR(builder.model().path.back().pose.x, builder.model().views.back().pose.x, 1e-9);
  EXPECT_GT(builder.model().region.area_m2(), 30.0);
}

// The walk's eleventh view merged 0.6 m from the truth without alignment:
// the loop aligner finds it where it really is, but that disagrees with the
// graph far beyond the drift the 4-10 m of path from the loop's other views
// may build up (3 cm + 1 %/m: 7-13 cm), so the loops are left out; a drift
// allowance of 20 %/m lets them in.
std::size_t loops_at_a_misplaced_view(const LayoutParams& params, const Walk& w, std::size_t& gated) {
  LayoutBuilder builder(params);
  constexpr std::size_t kMisplaced = 10;
  for (std::size_t k = 0; k < kMisplaced; ++k) EXPECT_TRUE(builder.add(w.models[k], w.odometry[k]).merged);
  const core::Pose2& t = w.truth[kMisplaced];
  const StepReport r = builder.add_at(w.models[kMisplaced], core::Pose2{t.x + 0.6, t.y, t.theta}, false);
  EXPECT_TRUE(r.merged);
  for (const posegraph::Edge& e : r.edges) {
    if (e.kind != posegraph::EdgeKind::kLoop) continue;
    // The loop measures where the view really is.
    const core::Pose2 truth = w.truth[e.from].between(w.truth[e.to]);
    EXPECT_NEAR(e.measurement.x, truth.x, 0.05) << e.from << " -> " << e.to;
    EXPECT_NEAR(e.measurement.y, truth.y, 0.05) << e.from << " -> " << e.to;
  }
  gated = builder.graph().loops_gated();
  return r.loops;
}

TEST(ViewGraph, ALoopFarOutsideTheDriftItsPathAllowsIsLeftOut) {
  LayoutParams params;
  const Walk w = walk_around(params);
  std::size_t gated = 0;
  EXPECT_EQ(loops_at_a_misplaced_view(params, w, gated), 0U);
  EXPECT_GE(gated, 1U);
  params.graph.loop_drift_sigma_per_m = 0.2;
  EXPECT_GE(loops_at_a_misplaced_view(params, w, gated), 1U);
  EXPECT_EQ(gated, 0U);
}

TEST(ViewGraph, ReplayOfTheJournaledEdgesAndPosesRebuildsTheSameModel) {
  LayoutParams params;
  const Walk w = walk_around(params);
  LayoutBuilder live(params);
  std::vector<std::vector<posegraph::Edge>> journal;
  std::vector<core::Pose2> estimates;
  for (std::size_t k = 0; k < w.models.size(); ++k) {
    const StepReport r = live.add(w.models[k], w.odometry[k]);
    journal.push_back(r.edges);
    estimates.push_back(r.alignment.pose);
  }
  ASSERT_TRUE(live.optimise(true).solve.ok);
  std::vector<core::Pose2> optimised(live.graph().poses().begin(), live.graph().poses().end());

  LayoutBuilder replayed(params);
  for (std::size_t k = 0; k < w.models.size(); ++k) (void)replayed.replay_at(w.models[k], estimates[k], journal[k]);
  EXPECT_EQ(replayed.graph().edges().size(), live.graph().edges().size());
  EXPECT_EQ(replayed.graph().loop_edges(), live.graph().loop_edges());
  ASSERT_TRUE(replayed.apply_poses(optimised));
  ASSERT_EQ(replayed.model().views.size(), live.model().views.size());
  for (std::size_t i = 0; i < live.model().views.size(); ++i) {
    EXPECT_DOUBLE_EQ(replayed.model().views[i].pose.x, live.model().views[i].pose.x);
    EXPECT_DOUBLE_EQ(replayed.model().views[i].pose.theta, live.model().views[i].pose.theta);
  }
  EXPECT_EQ(replayed.model().region.edge_count(), live.model().region.edge_count());
  EXPECT_DOUBLE_EQ(replayed.model().region.area_m2(), live.model().region.area_m2());
  EXPECT_FALSE(replayed.apply_poses(std::vector<core::Pose2>(3)));
}

TEST(ViewGraph, DisabledKeepsEveryViewWhereItWasMerged) {
  LayoutParams params;
  params.graph.enabled = false;
  const Walk w = walk_around(params);
  LayoutBuilder builder(params);
  for (std::size_t k = 0; k < w.models.size(); ++k) {
    const StepReport r = builder.add(w.models[k], w.odometry[k]);
    EXPECT_TRUE(r.edges.empty());
  }
  EXPECT_FALSE(builder.optimisation_due());
  EXPECT_EQ(builder.graph().nodes(), 0U);
  const GraphReport g = builder.optimise(true);
  EXPECT_FALSE(g.remerged);
}

}  // namespace
}  // namespace nbvscout::layout
