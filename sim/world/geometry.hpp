// Plane geometry of the world simulator: points, poses and wall segments in
// the world frame (REP-103: x forward, y left, yaw counter-clockwise; metres
// and radians), and the distance tests the ray caster and the collision
// checker share. Value types only: no allocation, every call O(1).
#pragma once

#include <algorithm>
#include <cmath>
#include <vector>

namespace nbvscout::world {

struct Vec2 {
  double x = 0.0;  // metres
  double y = 0.0;  // metres
};

[[nodiscard]] constexpr Vec2 operator+(Vec2 a, Vec2 b) noexcept { return {a.x + b.x, a.y + b.y}; }
[[nodiscard]] constexpr Vec2 operator-(Vec2 a, Vec2 b) noexcept { return {a.x - b.x, a.y - b.y}; }
[[nodiscard]] constexpr Vec2 operator*(double s, Vec2 a) noexcept { return {s * a.x, s * a.y}; }
[[nodiscard]] constexpr double dot(Vec2 a, Vec2 b) noexcept { return a.x * b.x + a.y * b.y; }
[[nodiscard]] constexpr double cross(Vec2 a, Vec2 b) noexcept { return a.x * b.y - a.y * b.x; }
[[nodiscard]] inline double norm(Vec2 a) noexcept { return std::hypot(a.x, a.y); }

struct Pose2 {
  double x = 0.0;    // metres
  double y = 0.0;    // metres
  double yaw = 0.0;  // radians, counter-clockwise from +x
};

// The pose `local` (given in the frame of `base`) expressed in base's parent frame.
[[nodiscard]] inline Pose2 compose(const Pose2& base, const Pose2& local) noexcept {
  const double c = std::cos(base.yaw);
  const double s = std::sin(base.yaw);
  return {base.x + c * local.x - s * local.y, base.y + s * local.x + c * local.y, base.yaw + local.yaw};
}

struct Segment {
  Vec2 a;
  Vec2 b;
};

// A closed polygon: the last point joins the first (not repeated).
using Ring = std::vector<Vec2>;

[[nodiscard]] inline double point_segment_distance(Vec2 p, Vec2 a, Vec2 b) noexcept {
  const Vec2 e = b - a;
  const double len2 = dot(e, e);
  const double t = len2 > 0.0 ? std::clamp(dot(p - a, e) / len2, 0.0, 1.0) : 0.0;
  return norm(p - (a + t * e));
}

// Distance between segments [a, b] and [c, d]; 0 when they cross or touch.
[[nodiscard]] inline double segment_segment_distance(Vec2 a, Vec2 b, Vec2 c, Vec2 d) noexcept {
  const Vec2 ab = b - a;
  const Vec2 cd = d - c;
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
