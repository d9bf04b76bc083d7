// PoseFusion on hand-made numbers: the correction and covariance of the
// information-form update, a direction the measurement does not fix, and
// the chi-square that gates it.
#include "offboard/layout/pose_fusion.hpp"

#include <gtest/gtest.h>

namespace nbvscout::layout {
namespace {

TEST(PoseFusion, EqualWeightsMeetHalfWayAndAnUnfixedDirectionStaysAtThePrediction) {
  // Prior sigma 0.1 m and 0.1 rad; the measurement as sure in x and theta,
  // blind along y (a corridor along y).
  const Eigen::Matrix3d prior = Eigen::Vector3d(0.01, 0.01, 0.01).asDiagonal();
  const Eigen::Matrix3d information = Eigen::Vector3d(100.0, 0.0, 100.0).asDiagonal();
  const core::Pose2 predicted{1.0, 2.0, 0.5};
  const PoseFusion f = PoseFusion::fuse(predicted, prior, core::Pose2{1.1, 2.5, 0.46}, information);
  EXPECT_NEAR(f.correction.x(), 0.05, 1e-12);
  EXPECT_NEAR(f.correction.y(), 0.0, 1e-12);
  EXPECT_NEAR(f.correction.z(), -0.02, 1e-12);
  EXPECT_NEAR(f.covariance(0, 0), 0.005, 1e-12);
  EXPECT_NEAR(f.covariance(1, 1), 0.01, 1e-12);
  // 0.05^2 * 100 on each side in x, 0.02^2 * 100 on each side in theta; y adds nothing.
  EXPECT_NEAR(f.chi2, 0.5 + 0.08, 1e-12);
  const core::Pose2 fused = f.apply(predicted);
  EXPECT_NEAR(fused.x, 1.05, 1e-12);
  EXPECT_NEAR(fused.y, 2.0, 1e-12);
  EXPECT_NEAR(fused.theta, 0.48, 1e-12);
}

TEST(PoseFusion, TheInnovationWrapsAcrossPi) {
  const Eigen::Matrix3d prior = Eigen::Vector3d(1.0, 1.0, 0.01).asDiagonal();
  const Eigen::Matrix3d information = Eigen::Vector3d(1.0, 1.0, 100.0).asDiagonal();
  const PoseFusion f = PoseFusion::fuse(core::Pose2{0.0, 0.0, 3.1}, prior, core::Pose2{0.0, 0.0, -3.1}, information);
  // -3.1 is 0.0832 rad on from 3.1, not 6.2 back.
  EXPECT_NEAR(f.correction.z(), 0.5 * (2.0 * 3.141592653589793 - 6.2), 1e-9);
  EXPECT_LT(f.chi2, 1.0);
}

TEST(PoseFusion, AMeasurementFarBeyondBothSigmasHasALargeChiSquare) {
  const Eigen::Matrix3d prior = Eigen::Vector3d(0.0004, 0.0004, 1e-4).asDiagonal();  // 2 cm, 0.01 rad
  const Eigen::Matrix3d information = Eigen::Vector3d(2500.0, 2500.0, 1e4).asDiagonal();
  const PoseFusion f = PoseFusion::fuse(core::Pose2{}, prior, core::Pose2{0.3, 0.0, 0.0}, information);
  // 0.3 m against sqrt(0.02^2 + 0.02^2) = 2.8 cm: chi-square (0.3 / 0.0283)^2 = 112.5.
  EXPECT_NEAR(f.chi2, 112.5, 1e-6);
}

}  // namespace
}  // namespace nbvscout::layout
