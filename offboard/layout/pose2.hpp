// Pose2: a rigid transform of the plane (SE(2)), x and y in metres and
// theta in radians counter-clockwise (REP-103). It maps points of a child
// frame (the sensor at one sensing position) into its parent (the layout's
// world frame): p_world = R(theta) p + (x, y).
//
// Memory: three doubles. Complexity: every operation O(1).
#pragma once

#include <cmath>

#include "offboard/layout/vec2.hpp"

namespace nbvscout::layout {

struct Pose2 {
  double x = 0.0;
  double y = 0.0;
  double theta = 0.0;

  [[nodiscard]] Vec2 apply(Vec2 p) const noexcept {
    const double c = std::cos(theta);
    const double s = std::sin(theta);
    return {c * p.x - s * p.y + x, s * p.x + c * p.y + y};
  }
  [[nodiscard]] Vec2 rotate(Vec2 v) const noexcept {
    const double c = std::cos(theta);
    const double s = std::sin(theta);
    return {c * v.x - s * v.y, s * v.x + c * v.y};
  }
  [[nodiscard]] Vec2 translation() const noexcept { return {x, y}; }
  [[nodiscard]] Pose2 inverse() const noexcept {
    const double c = std::cos(theta);
    const double s = std::sin(theta);
    return {-(c * x + s * y), s * x - c * y, -theta};
  }
  // this * other: first other, then this.
  [[nodiscard]] Pose2 compose(const Pose2& other) const noexcept {
    const Vec2 t = apply(other.translation());
    return {t.x, t.y, wrap_angle(theta + other.theta)};
  }
  // The pose of `to` seen from this pose: inverse() * to.
  [[nodiscard]] Pose2 between(const Pose2& to) const noexcept { return inverse().compose(to); }
};

// A Pose2 with its cosine and sine computed once, for applying one pose to
// many points.
struct PoseTrig {
  explicit PoseTrig(const Pose2& p) noexcept : c(std::cos(p.theta)), s(std::sin(p.theta)), x(p.x), y(p.y) {}
  [[nodiscard]] Vec2 apply(Vec2 p) const noexcept { return {c * p.x - s * p.y + x, s * p.x + c * p.y + y}; }
  [[nodiscard]] Vec2 rotate(Vec2 v) const noexcept { return {c * v.x - s * v.y, s * v.x + c * v.y}; }
  double c;
  double s;
  double x;
  double y;
};

}  // namespace nbvscout::layout
