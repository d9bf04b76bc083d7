// Plane geometry of the world simulator: wall segments and rings in the
// world frame (REP-103: x forward, y left, theta counter-clockwise; metres
// and radians; points and poses are core::Vec2 and core::Pose2), and the
// distance tests the ray caster and the collision checker share. Value types
// only: no allocation, every call O(1).
#pragma once

#include <algorithm>
#include <cmath>
#include <vector>

#include "core/pose2.hpp"
#include "core/vec2.hpp"

namespace nbvscout::world {

// The pose `local` (given in the frame of `base`) expressed in base's parent
// frame. Unlike core::Pose2::compose, theta is summed without wrapping.
[[nodiscard]] inline core::Pose2 compose(const core::Pose2& base, const core::Pose2& local) noexcept {
  const double c = std::cos(base.theta);
  const double s = std::sin(base.theta);
  return {base.x + c * local.x - s * local.y, base.y + s * local.x + c * local.y, base.theta + local.theta};
}

struct Segment {
  core::Vec2 a;
  core::Vec2 b;
};

// A closed polygon: the last point joins the first (not repeated).
using Ring = std::vector<core::Vec2>;

[[nodiscard]] inline double point_segment_distance(core::Vec2 p, core::Vec2 a, core::Vec2 b) noexcept {
  const core::Vec2 e = b - a;
  const double len2 = dot(e, e);
  const double t = len2 > 0.0 ? std::clamp(dot(p - a, e) / len2, 0.0, 1.0) : 0.0;
  return norm(p - (a + t * e));
}

// Distance between segments [a, b] and [c, d]; 0 when they cross or touch.
[[nodiscard]] inline double segment_segment_distance(core::Vec2 a, core::Vec2 b, core::Vec2 c, core::Vec2 d) noexcept {
  const core::Vec2 ab = b - a;
  const core::Vec2 cd = d - c;
  const double d1 = cross(ab, c - a);
  const double d2 = cross(ab, d - a);
  const double d3 = cross(cd, a - c);
  const double d4 = cross(cd, b - c);
  if (((d1 > 0.0 && d2 < 0.0) || (d1 < 0.0 && d2 > 0.0)) && ((d3 > 0.0 && d4 < 0.0) || (d3 < 0.0 && d4 > 0.0))) {
    return 0.0;
  }
  return std::min(std::min(point_segment_distance(a, c, d), point_segment_distance(b, c, d)),
                  std::min(point_segment_distance(c, a, b), point_segment_distance(d, a, b)));
}

// Twice the signed area (positive when counter-clockwise).
[[nodiscard]] inline double signed_area(const Ring& ring) noexcept {
  double twice = 0.0;
  for (std::size_t i = 0, n = ring.size(); i < n; ++i) twice += cross(ring[i], ring[(i + 1) % n]);
  return 0.5 * twice;
}

}  // namespace nbvscout::world
