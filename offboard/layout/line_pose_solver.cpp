#include "offboard/layout/line_pose_solver.hpp"

#include <cmath>

namespace nbvscout::layout {

void LinePoseSolver::reset(const core::Pose2& pose) noexcept {
  pose_ = pose;
  h_.setZero();
  g_.setZero();
  weight_ = 0.0;
  chi2_ = 0.0;
}

void LinePoseSolver::add(core::Vec2 local_point, core::Vec2 normal, double c, double weight) noexcept {
  const core::Vec2 rp = pose_.rotate(local_point);
  const double r = dot(normal, rp + pose_.translation()) - c;
  const Eigen::Vector3d j(normal.x, normal.y, dot(normal, perp(rp)));
  h_ += weight * j * j.transpose();
  g_ += weight * r * j;
  weight_ += weight;
  chi2_ += weight * r * r;
}

TranslationInformation LinePoseSolver::information() const noexcept {
  TranslationInformation info;
  Eigen::Matrix2d s = h_.topLeftCorner<2, 2>();
  if (h_(2, 2) > 1e-12) s -= h_.topRightCorner<2, 1>() * h_.bottomLeftCorner<1, 2>() / h_(2, 2);
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eig(s);
  info.weak = eig.eigenvalues()(0);
  info.strong = eig.eigenvalues()(1);
  info.weak_direction = core::Vec2{eig.eigenvectors()(0, 0), eig.eigenvectors()(1, 0)};
  return info;
}

std::optional<core::Pose2> LinePoseSolver::solve(const std::optional<core::Vec2>& along, double along_target) const noexcept {
  Eigen::Matrix3d h = h_;
  Eigen::Vector3d g = g_;
  if (along) {
    const double stiff = 1e3 * std::max(1.0, h_.trace());
    const Eigen::Vector3d j(along->x, along->y, 0.0);
    const double r = dot(*along, pose_.translation()) - along_target;
    h += stiff * j * j.transpose();
    g += stiff * r * j;
  }
  const Eigen::LDLT<Eigen::Matrix3d> ldlt(h);
  if (ldlt.info() != Eigen::Success || !ldlt.isPositive() || std::abs(ldlt.vectorD().minCoeff()) < 1e-12) {
    return std::nullopt;
  }
  const Eigen::Vector3d delta = -ldlt.solve(g);
  if (!delta.allFinite()) return std::nullopt;
  return core::Pose2{pose_.x + delta(0), pose_.y + delta(1), core::wrap_angle(pose_.theta + delta(2))};
}

}  // namespace nbvscout::layout
