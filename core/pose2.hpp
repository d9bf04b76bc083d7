// Pose2: a planar pose, and the rigid transform of the plane (SE(2)) it
// stands for; x and y in metres, theta in radians counter-clockwise
// (REP-103). The one pose type of the project: odometry (onboard/base), the
// link payloads, the layout, the simulator and the CARMEN reader all use it.
// It maps points of a child frame (the sensor at one sensing position) into
// its parent: p_parent = R(theta) p + (x, y).
//
// theta is not wrapped by the type: odometry keeps it continuous so that
// rotations by more than half a turn stay measurable. compose() wraps the
// result (core::wrap_angle), as the layout's pose chain needs.
//
// Memory: three doubles. Complexity: every operation O(1).
#pragma once

#include <cmath>

#include "core/angle.hpp"
#include "core/vec2.hpp"

namespace nbvscout::core {

struct Pose2 {
  double x = 0.0;      // metres
  double y = 0.0;      // metres
  double theta = 0.0;  // radians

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
  // this * other: first other, then this; theta wrapped.
  [[nodiscard]] Pose2 compose(const Pose2& other) const noexcept {
    const Vec2 t = apply(other.translation());
    return {t.x, t.y, wrap_angle(theta + other.theta)};
  }
  // The pose of `to` seen from this pose: inverse() * to.
  [[nodiscard]] Pose2 between(const Pose2& to) const noexcept { return inverse().compose(to); }
};

}  // namespace nbvscout::core
