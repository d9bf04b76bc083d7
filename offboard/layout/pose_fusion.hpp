// PoseFusion: one information-form Kalman update of a 2-D pose, and the
// chi-square of its innovation, shared by the tracking while driving
// (ExplorationSession) and the loop-closure gate (ViewGraph). A pose
// predicted with covariance P meets a measurement of information L, which
// may be singular: an alignment along a corridor knows nothing along its
// axis. The correction is (P^-1 + L)^-1 L v for the innovation v, and the
// chi-square is the fused cost, the prior's part plus the measurement's
// (d' P^-1 d + r' L r, with r = v - d), so a direction the measurement
// does not fix adds nothing to it. About 3 sigma on 3 degrees of freedom
// (chi-square 11.34, 99 %) separates a wrong association from a right one.
//
// Memory: none beyond the result. Complexity: O(1) (two 3x3 inverses).
#pragma once

#include <Eigen/Dense>

#include "core/pose2.hpp"

namespace nbvscout::layout {

struct PoseFusion {
  Eigen::Vector3d correction = Eigen::Vector3d::Zero();  // x, y (m), theta (rad), world frame
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();  // of the fused pose
  double chi2 = 0.0;

  // The prediction `predicted` (covariance `prior_covariance`, positive
  // definite) and a measurement `measured` of information `information`.
  [[nodiscard]] static PoseFusion fuse(const core::Pose2& predicted, const Eigen::Matrix3d& prior_covariance,
                                       const core::Pose2& measured, const Eigen::Matrix3d& information) {
    PoseFusion f;
    const Eigen::Matrix3d prior_information = prior_covariance.inverse();
    f.covariance = (prior_information + information).inverse();
    const Eigen::Vector3d innovation(measured.x - predicted.x, measured.y - predicted.y,
                                     core::wrap_angle(measured.theta - predicted.theta));
    f.correction = f.covariance * information * innovation;
    const Eigen::Vector3d rest = innovation - f.correction;
    f.chi2 = f.correction.dot(prior_information * f.correction) + rest.dot(information * rest);
    return f;
  }

  [[nodiscard]] core::Pose2 apply(const core::Pose2& predicted) const {
    return core::Pose2{predicted.x + correction.x(), predicted.y + correction.y(), predicted.theta + correction.z()};
  }
};

}  // namespace nbvscout::layout
