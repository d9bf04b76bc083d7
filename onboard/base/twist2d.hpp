// Twist2D: a planar body twist in REP-103 axes (v forward, w
// counter-clockwise), SI units; the velocity command and measurement of the
// differential-drive base. The pose it integrates into is core::Pose2
// (theta kept continuous by odometry; core::wrap_angle where a bearing is
// compared).
//
// Memory: 16 bytes. Complexity: O(1).
#pragma once

namespace nbvscout::base {

struct Twist2D {
  double v = 0.0;  // m/s, forward
  double w = 0.0;  // rad/s, counter-clockwise
};

}  // namespace nbvscout::base
