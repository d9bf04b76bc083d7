#include "onboard/fit/breakpoint_clusterer.hpp"

#include <algorithm>
#include <array>
#include <cmath>

namespace nbvscout::fit {

std::size_t find_clusters(std::span<const core::BeamPoint> points, double angle_increment,
                          const FitParams& params, std::span<Cluster> out) noexcept {
  if (points.empty() || out.empty()) return 0;
  // D_max / r for a gap of g beams, g = 1 .. max_gap_beams + 1 (0: never joins).
  std::array<double, kMaxGapBeams + 2> factor{};
  const std::size_t max_gap = std::min<std::size_t>(params.max_gap_beams, kMaxGapBeams) + 1;
  for (std::size_t g = 1; g <= max_gap; ++g) {
    const double dphi = static_cast<double>(g) * std::abs(angle_increment);
    factor[g] = dphi < params.breakpoint_lambda_rad
                    ? std::sin(dphi) / std::sin(params.breakpoint_lambda_rad - dphi)
                    : -1.0;
  }
  const double noise = 3.0 * params.range_sigma_m;
  auto same_surface = [&](const core::BeamPoint& a, const core::BeamPoint& b) {
    const auto gap = static_cast<std::size_t>(b.beam - a.beam);
    if (gap == 0 || gap > max_gap || factor[gap] < 0.0) return false;
    const double d_max = std::min(a.r, b.r) * factor[gap] + noise;
    const double dx = b.x - a.x;
    const double dy = b.y - a.y;
    return dx * dx + dy * dy <= d_max * d_max;
  };

  std::size_t n = 0;
  std::size_t begin = 0;
  for (std::size_t k = 1; k <= points.size(); ++k) {
    if (k < points.size() && same_surface(points[k - 1], points[k])) continue;
    if (n == out.size()) return n;
    out[n++] = Cluster{static_cast<std::uint16_t>(begin), static_cast<std::uint16_t>(k)};
    begin = k;
  }
  return n;
}

}  // namespace nbvscout::fit
