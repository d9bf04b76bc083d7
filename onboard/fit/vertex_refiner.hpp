// Vertex placement for a fitted cluster: total least squares per segment.
//
// The split-and-merge fit (uv_split_fitter.hpp) puts vertices on data
// points, so each vertex carries that beam's range noise. Here each segment's
// points get an orthogonal (total) least-squares line, and a vertex moves to
// the intersection of its two segments' lines; end vertices are the first
// and last points projected on their lines. Near-collinear neighbours (under
// 2 deg apart) or an intersection farther than 2 epsilon from the breakpoint
// keep the breakpoint projected on both lines, averaged. The result is then
// checked exactly: every point must stay within epsilon of the refined
// polyline, in the float precision it is stored in; otherwise the caller
// keeps the chord vertices, which meet the bound by construction.
//
// Memory: the caller's spans. Complexity: O(n) in the cluster's points.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>

#include "core/beam_point.hpp"
#include "core/point2f.hpp"

namespace nbvscout::fit {

// Writes breaks.size() vertices into `out` (which must hold that many) and
// returns true when the refined polyline meets the epsilon bound for every
// point of `points`.
[[nodiscard]] bool refine_vertices(std::span<const core::BeamPoint> points,
                                   std::span<const std::uint16_t> breaks, double epsilon_m,
                                   std::span<core::Point2f> out) noexcept;

// True if every point lies within epsilon of the polyline `vertices`, whose
// vertex t sits at breakpoint breaks[t] (points between two breakpoints are
// checked against that segment, a breakpoint against both of its segments).
[[nodiscard]] bool polyline_within_bound(std::span<const core::BeamPoint> points,
                                         std::span<const std::uint16_t> breaks,
                                         std::span<const core::Point2f> vertices, double epsilon_m) noexcept;

}  // namespace nbvscout::fit
