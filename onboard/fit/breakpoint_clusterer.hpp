// Clustering of a scan's points into runs that belong to one object surface.
//
// A sensor of infinite resolution would see a curve r(theta) that jumps
// exactly at occlusions. A real scan is split where consecutive points are
// farther apart than the adaptive breakpoint distance of Borges & Aldon
// (2004), chosen from the sensor's accuracy:
//   D_max = r * sin(dphi) / sin(lambda - dphi) + 3 sigma_r,
// the largest gap a surface at most (90 deg - lambda) from the ray direction
// can leave between two beams dphi apart, plus the range noise. Runs of
// invalid beams up to max_gap_beams are bridged (dphi grows with the gap);
// longer ones split.
//
// Memory: writes into the caller's span. Complexity: O(n) in the points.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>

#include "core/beam_point.hpp"
#include "onboard/fit/fit_params.hpp"

namespace nbvscout::fit {

// A run of points [begin, end) in the span of valid points.
struct Cluster {
  std::uint16_t begin = 0;
  std::uint16_t end = 0;
  [[nodiscard]] std::size_t size() const noexcept { return static_cast<std::size_t>(end - begin); }
};

// `points` are the scan's valid beams in beam order. Returns the number of
// clusters written to `out` (every point lies in exactly one cluster); if
// `out` is too small the tail is left out and the return equals out.size().
[[nodiscard]] std::size_t find_clusters(std::span<const core::BeamPoint> points, double angle_increment,
                                        const FitParams& params, std::span<Cluster> out) noexcept;

}  // namespace nbvscout::fit
