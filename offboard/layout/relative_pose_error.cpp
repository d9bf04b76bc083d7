#include "offboard/layout/relative_pose_error.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace nbvscout::layout {

ErrorStats error_stats(std::vector<double> values) {
  ErrorStats s;
  s.count = values.size();
  if (values.empty()) return s;
  std::sort(values.begin(), values.end());
  const std::size_t n = values.size();
  s.median = n % 2 == 1 ? values[n / 2] : 0.5 * (values[n / 2 - 1] + values[n / 2]);
  const auto rank = static_cast<std::size_t>(std::ceil(0.95 * static_cast<double>(n)));
  s.p95 = values[std::max<std::size_t>(rank, 1) - 1];
  s.mean = std::accumulate(values.begin(), values.end(), 0.0) / static_cast<double>(n);
  s.max = values.back();
  return s;
}

RelativePoseError relative_pose_error(std::span<const core::Pose2> estimate, std::span<const core::Pose2> reference) {
  const std::size_t n = std::min(estimate.size(), reference.size());
  std::vector<double> t;
  std::vector<double> r;
  for (std::size_t i = 0; i + 1 < n; ++i) {
    const core::Pose2 g = reference[i].between(reference[i + 1]);
    const core::Pose2 x = estimate[i].between(estimate[i + 1]);
    const core::Pose2 e = g.between(x);
    t.push_back(norm(e.translation()));
    r.push_back(std::abs(core::wrap_angle(e.theta)));
  }
  return RelativePoseError{error_stats(std::move(t)), error_stats(std::move(r))};
}

AbsoluteTrajectoryError absolute_trajectory_error(std::span<const core::Pose2> estimate,
                                                  std::span<const core::Pose2> reference) {
  AbsoluteTrajectoryError out;
  const std::size_t n = std::min(estimate.size(), reference.size());
  if (n == 0) return out;
  core::Vec2 me{0.0, 0.0};
  core::Vec2 mr{0.0, 0.0};
  for (std::size_t i = 0; i < n; ++i) {
    me = me + estimate[i].translation();
    mr = mr + reference[i].translation();
  }
  me = (1.0 / static_cast<double>(n)) * me;
  mr = (1.0 / static_cast<double>(n)) * mr;
  // The rotation that best carries the centred estimate onto the centred
  // reference: atan2 of the summed cross and dot products.
  double sc = 0.0;
  double ss = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const core::Vec2 e = estimate[i].translation() - me;
    const core::Vec2 r = reference[i].translation() - mr;
    sc += dot(e, r);
    ss += e.x * r.y - e.y * r.x;
  }
  const core::Pose2 rotation{0.0, 0.0, std::atan2(ss, sc)};
  std::vector<double> d;
  double sq = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const core::Vec2 e = rotation.rotate(estimate[i].translation() - me) + mr;
    const double err = norm(e - reference[i].translation());
    d.push_back(err);
    sq += err * err;
  }
  out.rmse_m = std::sqrt(sq / static_cast<double>(n));
  out.translation_m = error_stats(std::move(d));
  return out;
}

}  // namespace nbvscout::layout
