// Vec2: a point or vector of the plane, in metres, REP-103 axes (x forward,
// y left). Plain value type with the few operations the layout code needs.
//
// Memory: two doubles. Complexity: every operation O(1).
#pragma once

#include <cmath>
#include <numbers>

namespace nbvscout::layout {

struct Vec2 {
  double x = 0.0;
  double y = 0.0;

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
// Angle wrapped to [-pi, pi] (std::remainder: an odd multiple of pi may give either end).
[[nodiscard]] inline double wrap_angle(double a) noexcept { return std::remainder(a, 2.0 * std::numbers::pi); }

}  // namespace nbvscout::layout
