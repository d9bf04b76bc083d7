// Planar pose and body twist in REP-103 axes (x forward, y left, theta
// counter-clockwise), SI units. Odometry keeps theta continuous (it is not
// wrapped to [-pi, pi)), so rotations by more than half a turn stay
// measurable; wrap_angle() wraps where a bearing is compared.
//
// Memory: 24 / 16 bytes. Complexity: O(1).
#pragma once

#include <cmath>
#include <numbers>

namespace nbvscout::base {

struct Pose2D {
  double x = 0.0;      // m
  double y = 0.0;      // m
  double theta = 0.0;  // rad
};

struct Twist2D {
  double v = 0.0;  // m/s, forward
  double w = 0.0;  // rad/s, counter-clockwise
};

[[nodiscard]] inline double wrap_angle(double a) noexcept {
  return std::remainder(a, 2.0 * std::numbers::pi);
}

}  // namespace nbvscout::base
