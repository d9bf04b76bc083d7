// Vec2: a point or vector of the plane, in metres, REP-103 axes (x forward,
// y left). The one plane vector of the project (layout, NBV planner,
// explorer and simulator); a plain value type with the few operations they
// need. Onboard fixed-capacity storage uses Point2f (core/point2f.hpp).
//
// Memory: two doubles. Complexity: every operation O(1).
#pragma once

#include <cmath>

namespace nbvscout::core {

struct Vec2 {
  double x = 0.0;  // metres
  double y = 0.0;  // metres

  friend constexpr Vec2 operator+(Vec2 a, Vec2 b) noexcept { return {a.x + b.x, a.y + b.y}; }
  friend constexpr Vec2 operator-(Vec2 a, Vec2 b) noexcept { return {a.x - b.x, a.y - b.y}; }
  friend constexpr Vec2 operator*(double s, Vec2 a) noexcept { return {s * a.x, s * a.y}; }
  friend constexpr bool operator==(Vec2 a, Vec2 b) noexcept = default;
};

[[nodiscard]] constexpr double dot(Vec2 a, Vec2 b) noexcept { return a.x * b.x + a.y * b.y; }
// z of the 3-D cross product: > 0 when b is counter-clockwise of a.
[[nodiscard]] constexpr double cross(Vec2 a, Vec2 b) noexcept { return a.x * b.y - a.y * b.x; }
[[nodiscard]] inline double norm(Vec2 a) noexcept { return std::hypot(a.x, a.y); }
[[nodiscard]] inline double bearing(Vec2 a) noexcept { return std::atan2(a.y, a.x); }
[[nodiscard]] constexpr Vec2 perp(Vec2 a) noexcept { return {-a.y, a.x}; }  // +90 deg
[[nodiscard]] inline Vec2 polar(double range, double angle) noexcept {
  return {range * std::cos(angle), range * std::sin(angle)};
}

}  // namespace nbvscout::core
