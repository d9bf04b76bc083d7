// line_crossing: where the line p + t d meets the line through a segment
// [a, b], as the two parameters t (along d, in units of d's length) and s
// (along the segment, 0 at a, 1 at b). The one ray-segment intersection of
// the project: the NBV planner's view estimates and sight lines and the
// simulator's ray caster all call it, and each applies its own bounds (a ray
// cast keeps s in [0, 1], a crossing count that must see a shared vertex once
// keeps s in [0, 1)). Parallel lines (a zero cross product) have no crossing:
// a ray along a polyline is caught by the neighbouring segments.
//
// Memory: none. Complexity: O(1); allocates nothing, throws nothing.
#pragma once

#include <optional>

#include "core/vec2.hpp"

namespace nbvscout::core {

struct LineCrossing {
  double t = 0.0;    // along the ray: p + t d
  double s = 0.0;    // along the segment: a + s (b - a)
  double den = 0.0;  // cross(d, b - a): |den| / (|d| |b - a|) is the cosine of the incidence
};

[[nodiscard]] constexpr std::optional<LineCrossing> line_crossing(Vec2 p, Vec2 d, Vec2 a, Vec2 b) noexcept {
  const Vec2 e = b - a;
  const double den = cross(d, e);
  if (den == 0.0) return std::nullopt;
  const Vec2 w = a - p;
  return LineCrossing{cross(w, e) / den, cross(w, d) / den, den};
}

}  // namespace nbvscout::core
