// Per-step relative pose error (RPE, Sturm et al. 2012, as evo computes it
// with delta = 1 frame): for consecutive poses i, i+1 of an estimate X and a
// reference G,
//   E_i = (G_i^-1 G_{i+1})^-1 (X_i^-1 X_{i+1}),
// and the statistics of |translation(E_i)| (metres) and |rotation(E_i)|
// (radians). Relative errors do not depend on the frames the two
// trajectories are expressed in, so no alignment is needed.
//
// Absolute trajectory error (ATE, Sturm et al. 2012): the estimate's
// positions carried onto the reference's by the rigid planar transform that
// fits them best in least squares (Umeyama 1991 without scale), then the
// statistics and the RMS of the remaining position differences (metres).
//
// Memory: O(n). Complexity: O(n log n) (the sort for the percentiles).
#pragma once

#include <cstddef>
#include <span>
#include <vector>

#include "core/pose2.hpp"

namespace nbvscout::layout {

struct ErrorStats {
  std::size_t count = 0;
  double median = 0.0;
  double p95 = 0.0;  // nearest-rank 95th percentile
  double mean = 0.0;
  double max = 0.0;
};

struct RelativePoseError {
  ErrorStats translation_m;
  ErrorStats rotation_rad;
};

[[nodiscard]] ErrorStats error_stats(std::vector<double> values);

struct AbsoluteTrajectoryError {
  ErrorStats translation_m;
  double rmse_m = 0.0;
};

// Pairs estimate[i] with reference[i]; the shorter length counts.
[[nodiscard]] RelativePoseError relative_pose_error(std::span<const core::Pose2> estimate,
                                                    std::span<const core::Pose2> reference);
// Pairs estimate[i] with reference[i]; the shorter length counts.
[[nodiscard]] AbsoluteTrajectoryError absolute_trajectory_error(std::span<const core::Pose2> estimate,
                                                                std::span<const core::Pose2> reference);

}  // namespace nbvscout::layout
