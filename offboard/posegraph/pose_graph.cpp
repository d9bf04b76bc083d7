#include "offboard/posegraph/pose_graph.hpp"

#include <ceres/ceres.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <numbers>

namespace nbvscout::posegraph {

namespace {

template <typename T>
T wrap(const T& a) {
  // ceres::floor keeps the expression differentiable for Jets.
  const T two_pi(2.0 * std::numbers::pi);
  return a - two_pi * ceres::floor((a + T(std::numbers::pi)) / two_pi);
}

// r = L [ R(ta)^T (pb - pa) - p_ab ; wrap(tb - ta - t_ab) ], poses as (x, y, theta) blocks.
class RelativePoseResidual {
 public:
  RelativePoseResidual(const core::Pose2& z, const Eigen::Matrix3d& sqrt_information)
      : z_(z), l_(sqrt_information) {}

  template <typename T>
  bool operator()(const T* a, const T* b, T* residual) const {
    const T c = ceres::cos(a[2]);
    const T s = ceres::sin(a[2]);
    const T dx = b[0] - a[0];
    const T dy = b[1] - a[1];
    Eigen::Matrix<T, 3, 1> e;
    e(0) = c * dx + s * dy - T(z_.x);
    e(1) = -s * dx + c * dy - T(z_.y);
    e(2) = wrap(b[2] - a[2] - T(z_.theta));
    Eigen::Map<Eigen::Matrix<T, 3, 1>> r(residual);
    r = l_.template cast<T>() * e;
    return true;
  }

 private:
  core::Pose2 z_;
  Eigen::Matrix3d l_;
};

// L with L^T L = the symmetric part of `information`, negative eigenvalues clipped.
Eigen::Matrix3d square_root(const Eigen::Matrix3d& information) {
  const Eigen::Matrix3d sym = 0.5 * (information + information.transpose());
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(sym);
  const Eigen::Vector3d root = eig.eigenvalues().cwiseMax(0.0).cwiseSqrt();
  return root.asDiagonal() * eig.eigenvectors().transpose();
}

Eigen::Vector3d edge_error(const core::Pose2& a, const core::Pose2& b, const core::Pose2& z) {
  const core::Pose2 rel = a.between(b);
  return {rel.x - z.x, rel.y - z.y, core::wrap_angle(b.theta - a.theta - z.theta)};
}

}  // namespace

const char* describe(EdgeKind kind) noexcept {
  switch (kind) {
    case EdgeKind::kOdometry:
      return "odometry";
    case EdgeKind::kAlignment:
      return "alignment";
    case EdgeKind::kLoop:
      return "loop";
  }
  return "unknown";
}

std::uint32_t PoseGraph::add_node(const core::Pose2& initial) {
  poses_.push_back(initial);
  return static_cast<std::uint32_t>(poses_.size() - 1);
}

bool PoseGraph::add_edge(const Edge& edge) {
  if (edge.from >= poses_.size() || edge.to >= poses_.size() || edge.from == edge.to) return false;
  if (!edge.information.allFinite()) return false;
  edges_.push_back(edge);
  return true;
}

void PoseGraph::clear() noexcept {
  poses_.clear();
  edges_.clear();
}

double PoseGraph::chi2(const Edge& edge) const noexcept {
  const Eigen::Vector3d e = edge_error(poses_[edge.from], poses_[edge.to], edge.measurement);
  return e.dot(0.5 * (edge.information + edge.information.transpose()) * e);
}

OptimiseReport PoseGraph::optimise(const OptimiseParams& params) {
  OptimiseReport report;
  if (poses_.size() < 2 || edges_.empty()) {
    report.ok = true;
    report.message = "nothing to optimise";
    return report;
  }
  const auto t0 = std::chrono::steady_clock::now();
  std::vector<std::array<double, 3>> x(poses_.size());
  for (std::size_t i = 0; i < poses_.size(); ++i) x[i] = {poses_[i].x, poses_[i].y, poses_[i].theta};

  // The problem owns the cost and loss functions (one of each per edge).
  ceres::Problem problem;
  for (const Edge& e : edges_) {
    auto* cost = new ceres::AutoDiffCostFunction<RelativePoseResidual, 3, 3, 3>(
        new RelativePoseResidual(e.measurement, square_root(e.information)));
    ceres::LossFunction* loss =
        new ceres::CauchyLoss(params.robust_scale);
    problem.AddResidualBlock(cost, loss, x[e.from].data(), x[e.to].data());
  }
  // The gauge: the lowest node in any edge is held (node 0 unless it has none).
  for (std::array<double, 3>& xi : x) {
    if (problem.HasParameterBlock(xi.data())) {
      problem.SetParameterBlockConstant(xi.data());
      break;
    }
  }
  ceres::Solver::Options options;
  options.linear_solver_type = ceres::SPARSE_NORMAL_CHOLESKY;
  options.max_num_iterations = static_cast<int>(params.max_iterations);
  options.function_tolerance = params.function_tolerance;
  options.num_threads = 1;
  options.logging_type = ceres::SILENT;
  options.minimizer_progress_to_stdout = false;
  ceres::Solver::Summary summary;
  ceres::Solve(options, &problem, &summary);

  report.ok = summary.IsSolutionUsable();
  report.message = summary.BriefReport();
  report.iterations = static_cast<std::uint32_t>(summary.iterations.size());
  report.initial_cost = summary.initial_cost;
  report.final_cost = summary.final_cost;
  if (report.ok) {
    for (std::size_t i = 0; i < poses_.size(); ++i) {
      const core::Pose2 p{x[i][0], x[i][1], core::wrap_angle(x[i][2])};
      report.max_shift_m = std::max(report.max_shift_m, std::hypot(p.x - poses_[i].x, p.y - poses_[i].y));
      report.max_turn_rad = std::max(report.max_turn_rad, std::abs(core::wrap_angle(p.theta - poses_[i].theta)));
      poses_[i] = p;
    }
  }
  report.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return report;
}

}  // namespace nbvscout::posegraph
