// PoseGraph: the 2-D pose graph of a layout's views and its optimisation,
// after the pose_graph_2d example of Ceres Solver (Agarwal, Mierle et al.)
// and the graph SLAM of Karto and Cartographer: nodes are sensor poses
// (x, y, theta) in the world frame, edges relative poses measured between
// two of them (odometry, an alignment, a loop closure), each with its 3x3
// information matrix. Optimisation minimises
//   sum_e rho_e( || L_e r_e ||^2 ),  r_e = [ R(theta_a)^T (p_b - p_a) - p_ab ;
//                                            wrap(theta_b - theta_a - theta_ab) ]
// with L_e^T L_e the edge's information, over every pose but the lowest
// node in an edge (node 0, the first view, whose frame is the world's),
// which fixes the gauge. rho_e is Cauchy's rho(s) = c^2 log(1 + s / c^2)
// (c = robust_scale, in sigmas) on every edge, so a wrong match or a wheel
// slip, whose whitened residual is many sigmas, pulls with a force that
// falls as it grows and cannot bend the rest of the graph.
// Levenberg-Marquardt with sparse Cholesky on the normal equations, one
// thread, so results are reproducible.
//
// An information matrix may be singular (a corridor's alignment knows
// nothing along the corridor): the other edges, odometry at least, must
// then constrain that direction. The square root is taken from the
// eigen-decomposition, so a zero eigenvalue is no error.
//
// Memory: O(N + E) for N nodes and E edges (plus Ceres' problem while
// optimising, O(N + E) as well). Complexity: add_node, add_edge O(1);
// optimise at most max_iterations sparse factorisations, each about
// O(N^1.5) for a planar graph's fill-in.
#pragma once

#include <Eigen/Dense>

#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "core/pose2.hpp"

namespace nbvscout::posegraph {

enum class EdgeKind : std::uint8_t { kOdometry, kAlignment, kLoop };

[[nodiscard]] const char* describe(EdgeKind kind) noexcept;

struct Edge {
  std::uint32_t from = 0;
  std::uint32_t to = 0;
  core::Pose2 measurement;  // pose of `to` in the frame of `from`
  Eigen::Matrix3d information = Eigen::Matrix3d::Identity();  // of (x, y, theta), in 1/m^2, 1/(m rad), 1/rad^2
  EdgeKind kind = EdgeKind::kOdometry;
};

struct OptimiseParams {
  std::uint32_t max_iterations = 50;
  double robust_scale = 2.0;            // Cauchy's c, in sigmas of the whitened residual
  double function_tolerance = 1e-10;    // relative change of the cost that ends the solve
};

struct OptimiseReport {
  bool ok = false;
  std::string message;       // Ceres' summary line, or why nothing ran
  std::uint32_t iterations = 0;
  double initial_cost = 0.0;
  double final_cost = 0.0;
  double seconds = 0.0;      // wall time of the solve
  double max_shift_m = 0.0;  // the largest translation of a node
  double max_turn_rad = 0.0; // the largest rotation of a node
};

class PoseGraph {
 public:
  // Returns the new node's index.
  std::uint32_t add_node(const core::Pose2& initial);
  // Both ends must be nodes already; an edge from a node to itself is refused (false).
  [[nodiscard]] bool add_edge(const Edge& edge);
  void set_pose(std::uint32_t node, const core::Pose2& pose) { poses_.at(node) = pose; }
  void clear() noexcept;

  [[nodiscard]] std::size_t nodes() const noexcept { return poses_.size(); }
  [[nodiscard]] std::span<const core::Pose2> poses() const noexcept { return poses_; }
  [[nodiscard]] std::span<const Edge> edges() const noexcept { return edges_; }
  // The whitened squared residual ||L r||^2 of an edge at the current poses.
  [[nodiscard]] double chi2(const Edge& edge) const noexcept;

  // Optimises every pose but node 0 in place (none when there are fewer than two nodes).
  [[nodiscard]] OptimiseReport optimise(const OptimiseParams& params);

 private:
  std::vector<core::Pose2> poses_;
  std::vector<Edge> edges_;
};

}  // namespace nbvscout::posegraph
