// Per-step relative pose error (RPE, Sturm et al. 2012, as evo computes it
// with delta = 1 frame): for consecutive poses i, i+1 of an estimate X and a
// reference G,
//   E_i = (G_i^-1 G_{i+1})^-1 (X_i^-1 X_{i+1}),
// and the statistics of |translation(E_i)| (metres) and |rotation(E_i)|
// (radians). Relative errors do not depend on the frames the two
// trajectories are expressed in, so no alignment is needed.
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

// Pairs estimate[i] with reference[i]; the shorter length counts.
[[nodiscard]] RelativePoseError relative_pose_error(std::span<const core::Pose2> estimate,
                                                    std::span<const core::Pose2> reference);

}  // namespace nbvscout::layout
