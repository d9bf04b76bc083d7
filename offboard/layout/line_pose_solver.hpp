// LinePoseSolver: the least-squares transform T(x, y, theta) that carries
// points of a local model onto lines of the layout, the step the paper's
// alignment repeats for every correspondence. Each constraint is a local
// point p, a world line n . q = c (n a unit normal) and a weight w; the
// cost is sum w (n . (R(theta) p + t) - c)^2. One Gauss-Newton step is
// solved from the 3x3 normal equations (Eigen, LDLT).
//
// The translation's information after theta is eliminated (the Schur
// complement S = Htt - Htr Hrr^-1 Hrt, in metres of weighted perpendicular
// length when weights are lengths) tells whether the lines fix the
// translation: in a corridor of parallel walls S has one small eigenvalue,
// along the walls. solve() can then pin that direction to a target (from
// endpoints and odometry, ModelAligner) with a stiff prior instead of
// leaving it to the lines.
//
// Memory: O(1) (the normal equations are accumulated as constraints come).
// Complexity: add O(1), solve O(1).
#pragma once

#include <Eigen/Dense>

#include <optional>

#include "core/pose2.hpp"
#include "core/vec2.hpp"

namespace nbvscout::layout {

struct TranslationInformation {
  double weak = 0.0;    // smallest eigenvalue of S
  double strong = 0.0;  // largest eigenvalue of S
  core::Vec2 weak_direction{1.0, 0.0};
};

class LinePoseSolver {
 public:
  // Linearises about `pose`; clears the constraints.
  void reset(const core::Pose2& pose) noexcept;
  void add(core::Vec2 local_point, core::Vec2 normal, double c, double weight) noexcept;

  [[nodiscard]] TranslationInformation information() const noexcept;
  // The normal equations' matrix sum w J J^T of (x, y, theta) at the linearisation pose.
  [[nodiscard]] const Eigen::Matrix3d& hessian() const noexcept { return h_; }
  [[nodiscard]] double weight() const noexcept { return weight_; }
  [[nodiscard]] double weighted_squared_residual() const noexcept { return chi2_; }

  // One Gauss-Newton step from the linearisation pose. If `along` is set,
  // the translation component along that unit direction is pulled to
  // `along_target` (metres, the dot product of the translation with it).
  // nullopt if the normal equations are singular.
  [[nodiscard]] std::optional<core::Pose2> solve(const std::optional<core::Vec2>& along = std::nullopt,
                                           double along_target = 0.0) const noexcept;

 private:
  core::Pose2 pose_;
  Eigen::Matrix3d h_ = Eigen::Matrix3d::Zero();
  Eigen::Vector3d g_ = Eigen::Vector3d::Zero();
  double weight_ = 0.0;
  double chi2_ = 0.0;
};

}  // namespace nbvscout::layout
