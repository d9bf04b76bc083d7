// PoseGraph on tiny hand-made graphs: a square loop whose odometry drifts,
// a wrong loop closure held off by the robust loss, and a corridor whose
// alignments know nothing along it.
#include "offboard/posegraph/pose_graph.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

namespace nbvscout::posegraph {
namespace {

constexpr double kPi = std::numbers::pi;

Eigen::Matrix3d information(double sigma_m, double sigma_rad) {
  return Eigen::Vector3d(1.0 / (sigma_m * sigma_m), 1.0 / (sigma_m * sigma_m), 1.0 / (sigma_rad * sigma_rad))
      .asDiagonal();
}

// Four views at the corners of a 4 m square, each turned a quarter left.
std::vector<core::Pose2> square() {
  return {{0.0, 0.0, 0.0}, {4.0, 0.0, kPi / 2}, {4.0, 4.0, kPi}, {0.0, 4.0, -kPi / 2}};
}

// Odometry with a known drift: 4% too long and 3 deg too far left per step.
core::Pose2 drifted(const core::Pose2& step) { return {1.04 * step.x, 1.04 * step.y, step.theta + 3.0 * kPi / 180.0}; }

// Nodes at the drifted odometry's dead reckoning; odometry edges (sigma
// 10 cm, 3 deg) and alignments (1 cm, 0.3 deg) between consecutive views,
// and the loop closure 3 -> 0 measured as `loop`.
PoseGraph square_graph(const core::Pose2& loop) {
  const std::vector<core::Pose2> truth = square();
  PoseGraph g;
  core::Pose2 dead = truth[0];
  g.add_node(dead);
  for (std::uint32_t i = 1; i < truth.size(); ++i) {
    const core::Pose2 step = truth[i - 1].between(truth[i]);
    dead = dead.compose(drifted(step));
    g.add_node(dead);
    EXPECT_TRUE(g.add_edge(Edge{i - 1, i, drifted(step), information(0.10, 3.0 * kPi / 180.0), EdgeKind::kOdometry}));
    EXPECT_TRUE(g.add_edge(Edge{i - 1, i, step, information(0.01, 0.3 * kPi / 180.0), EdgeKind::kAlignment}));
  }
  EXPECT_TRUE(g.add_edge(Edge{3, 0, loop, information(0.01, 0.3 * kPi / 180.0), EdgeKind::kLoop}));
  return g;
}

double worst_error_m(const PoseGraph& g, const std::vector<core::Pose2>& truth) {
  double worst = 0.0;
  for (std::size_t i = 0; i < truth.size(); ++i) {
    worst = std::max(worst, std::hypot(g.poses()[i].x - truth[i].x, g.poses()[i].y - truth[i].y));
  }
  return worst;
}

TEST(PoseGraph, SquareLoopWithDriftingOdometryComesBackWithinOneCentimetre) {
  const std::vector<core::Pose2> truth = square();
  PoseGraph g = square_graph(truth[3].between(truth[0]));
  ASSERT_GT(worst_error_m(g, truth), 0.3) << "the dead reckoning must start far off for the test to mean anything";
  const OptimiseReport r = g.optimise(OptimiseParams{});
  ASSERT_TRUE(r.ok) << r.message;
  for (std::size_t i = 0; i < truth.size(); ++i) {
    EXPECT_NEAR(g.poses()[i].x, truth[i].x, 0.01) << "node " << i;
    EXPECT_NEAR(g.poses()[i].y, truth[i].y, 0.01) << "node " << i;
    EXPECT_NEAR(core::wrap_angle(g.poses()[i].theta - truth[i].theta), 0.0, 0.2 * kPi / 180.0) << "node " << i;
  }
  EXPECT_GT(r.max_shift_m, 0.3);
  EXPECT_LT(r.final_cost, r.initial_cost);
  // Node 0 holds the gauge.
  EXPECT_DOUBLE_EQ(g.poses()[0].x, 0.0);
  EXPECT_DOUBLE_EQ(g.poses()[0].theta, 0.0);
}

TEST(PoseGraph, WrongLoopClosureDoesNotBendTheGraphUnderTheRobustLoss) {
  const std::vector<core::Pose2> truth = square();
  // A loop closure 1.5 m and 20 deg off, as confident as the good alignments.
  const core::Pose2 wrong = truth[3].between(truth[0]).compose(core::Pose2{1.5, -0.5, 20.0 * kPi / 180.0});
  PoseGraph robust = square_graph(wrong);
  ASSERT_TRUE(robust.optimise(OptimiseParams{}).ok);
  EXPECT_LT(worst_error_m(robust, truth), 0.02);
  // The same graph with a loss that does not fall off (a huge Cauchy scale
  // is least squares) is bent by decimetres: the test can tell the two apart.
  PoseGraph plain = square_graph(wrong);
  OptimiseParams least_squares;
  least_squares.robust_scale = 1e6;
  ASSERT_TRUE(plain.optimise(least_squares).ok);
  EXPECT_GT(worst_error_m(plain, truth), 0.1);
  // The wrong edge is left with a residual of many sigmas.
  EXPECT_GT(robust.chi2(robust.edges().back()), 100.0);
}

TEST(PoseGraph, CorridorAlignmentLeavesTheDirectionAlongItToOdometry) {
  // Five views 1 m apart along a corridor on the x axis. The alignments
  // claim 1.3 m steps, but their information along x is zero (parallel
  // walls): odometry's 1 m must win along x. Across and in rotation both
  // count, by their information: odometry's 5 cm drift across (sigma 5 cm)
  // against the alignments' 0 (sigma 1 cm) leaves 5 cm / 26 per step.
  PoseGraph g;
  g.add_node(core::Pose2{});
  for (std::uint32_t i = 1; i < 5; ++i) {
    g.add_node(core::Pose2{1.2 * i, 0.1 * i, 0.05});
    EXPECT_TRUE(g.add_edge(Edge{i - 1, i, core::Pose2{1.0, 0.05, 0.02}, information(0.05, 2.0 * kPi / 180.0),
                                EdgeKind::kOdometry}));
    Eigen::Matrix3d along_free = information(0.01, 0.2 * kPi / 180.0);
    along_free(0, 0) = 0.0;
    EXPECT_TRUE(g.add_edge(Edge{i - 1, i, core::Pose2{1.3, 0.0, 0.0}, along_free, EdgeKind::kAlignment}));
  }
  ASSERT_TRUE(g.optimise(OptimiseParams{}).ok);
  for (std::uint32_t i = 1; i < 5; ++i) {
    EXPECT_NEAR(g.poses()[i].x, 1.0 * i, 0.01) << "node " << i;
    EXPECT_NEAR(g.poses()[i].y, i * 0.05 / 26.0, 0.0005 * i) << "node " << i;  // theta couples in a little
    EXPECT_NEAR(g.poses()[i].theta, 0.0, 0.001) << "node " << i;
  }
}

TEST(PoseGraph, RefusesEdgesToMissingOrSameNodesAndNonFiniteInformation) {
  PoseGraph g;
  g.add_node(core::Pose2{});
  g.add_node(core::Pose2{1.0, 0.0, 0.0});
  EXPECT_FALSE(g.add_edge(Edge{0, 2, core::Pose2{}, Eigen::Matrix3d::Identity(), EdgeKind::kOdometry}));
  EXPECT_FALSE(g.add_edge(Edge{1, 1, core::Pose2{}, Eigen::Matrix3d::Identity(), EdgeKind::kOdometry}));
  Eigen::Matrix3d nan = Eigen::Matrix3d::Identity();
  nan(1, 1) = std::nan("");
  EXPECT_FALSE(g.add_edge(Edge{0, 1, core::Pose2{}, nan, EdgeKind::kOdometry}));
  EXPECT_TRUE(g.edges().empty());
  const OptimiseReport r = g.optimise(OptimiseParams{});
  EXPECT_TRUE(r.ok);
  EXPECT_EQ(r.iterations, 0U);
  EXPECT_DOUBLE_EQ(g.poses()[1].x, 1.0);
}

TEST(PoseGraph, AnglesWrapAcrossPlusMinusPi) {
  // Two views facing backwards, 179 deg and -179 deg: the step is 2 deg, not 358.
  PoseGraph g;
  g.add_node(core::Pose2{0.0, 0.0, 179.0 * kPi / 180.0});
  g.add_node(core::Pose2{-1.0, 0.0, 179.0 * kPi / 180.0});
  EXPECT_TRUE(g.add_edge(Edge{0, 1, core::Pose2{1.0, 0.0, 2.0 * kPi / 180.0}, information(0.01, 0.01), EdgeKind::kAlignment}));
  ASSERT_TRUE(g.optimise(OptimiseParams{}).ok);
  EXPECT_NEAR(core::wrap_angle(g.poses()[1].theta - (-179.0 * kPi / 180.0)), 0.0, 1e-6);
}

}  // namespace
}  // namespace nbvscout::posegraph
