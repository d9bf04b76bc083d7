// Polyline fit of one cluster by split-and-merge in the paper's (u, v) space.
//
// With theta measured in a frame where the cluster lies in front of the
// sensor, u = cos(theta)/sin(theta) and v = 1/(r sin(theta)) map the line
// b*x + a*y = 1 to the straight line v = a + b*u, and the ordering of the
// beams along the noise-free theta axis to an ordering along u. A point is
// within epsilon of the (x, y) line exactly when
//   |v - a - b*u| <= e = epsilon * v * sqrt(a^2 + b^2),
// the position-dependent bound of Gonzalez-Banos et al. (1999). The split
// step tests the chord between a run's end points against that bound and
// splits at the worst point; the merge step then removes every breakpoint
// whose neighbours' chord still satisfies it.
//
// Degenerate cases. The (u, v) form needs sin(theta) != 0 inside a run: in
// a frame rotated to the run's mid-bearing that holds for any run spanning
// less than 180 deg, and the bound multiplied through by 1/v = r sin(theta)
// > 0 becomes |1 - b*x - a*y| <= epsilon * sqrt(a^2 + b^2), which is the same
// in every rotated frame, so the test is evaluated on sensor-frame
// coordinates without trigonometry or division per point. A chord whose line
// passes through the sensor (end bearings 180 deg apart) has no (a, b); such
// a run is split at its middle. Finally the exact point-to-segment distance
// in (x, y) is checked for every point, because near a vertex the
// perpendicular foot can leave the segment; any violation adds a
// breakpoint. A run of two points has no interior point, so the loop always
// ends with the bound met.
//
// Memory: the caller's spans only. Complexity: O(n log n) typical, O(n^2)
// worst case, in the cluster's n points.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>

#include "core/beam_point.hpp"

namespace nbvscout::fit {

struct IndexRange {
  std::uint16_t first = 0;
  std::uint16_t last = 0;
};

// Breakpoints of the fitted polyline: increasing indices into `points`, the
// first 0 and the last points.size() - 1. `breaks` and `stack` need
// points.size() entries each. Returns the number of breakpoints (0 if the
// spans are too small or there are fewer than 2 points).
[[nodiscard]] std::size_t fit_breakpoints(std::span<const core::BeamPoint> points, double epsilon_m,
                                          std::span<std::uint16_t> breaks,
                                          std::span<IndexRange> stack) noexcept;

// True if every point strictly between first and last is within epsilon of
// the chord, by the (u, v) test above.
[[nodiscard]] bool chord_within_bound(std::span<const core::BeamPoint> points, std::size_t first,
                                      std::size_t last, double epsilon_m) noexcept;

}  // namespace nbvscout::fit
