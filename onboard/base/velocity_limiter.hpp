// VelocityLimiter: bounds a commanded body twist before it reaches the
// wheels.
//
// In order: clamp |v| and |w| to their maxima; scale v and w together so that
// neither wheel exceeds max_wheel_speed (keeping the path's curvature); then
// move the output toward that target by at most accel * dt in v and alpha *
// dt in w (the same ramp brakes, so a controlled stop is a target of zero);
// a ramp output above the wheel limit is scaled down the same way.
// The ramp is what keeps wheel slip low; the drives' quick stop bypasses it.
//
// Memory: 64 bytes. Complexity: O(1) per call.
#pragma once

#include <algorithm>
#include <cmath>

#include "onboard/base/base_config.hpp"
#include "onboard/base/diff_drive_kinematics.hpp"
#include "onboard/base/twist2d.hpp"

namespace nbvscout::base {

class VelocityLimiter {
 public:
  void configure(const BaseConfig& c) noexcept {
    max_v_ = c.max_linear_speed_mps;
    max_w_ = c.max_angular_speed_radps;
    max_a_ = c.max_linear_accel_mps2;
    max_alpha_ = c.max_angular_accel_radps2;
    max_wheel_ = c.max_wheel_speed_mps;
    half_track_ = c.track_width_m / 2.0;
    output_ = {};
  }

  [[nodiscard]] Twist2D apply(Twist2D target, double dt) noexcept {
    target.v = std::clamp(target.v, -max_v_, max_v_);
    target.w = std::clamp(target.w, -max_w_, max_w_);
    const double wheel = std::fabs(target.v) + std::fabs(target.w) * half_track_;
    if (wheel > max_wheel_) {
      const double k = max_wheel_ / wheel;
      target.v *= k;
      target.w *= k;
    }
    output_.v += std::clamp(target.v - output_.v, -max_a_ * dt, max_a_ * dt);
    output_.w += std::clamp(target.w - output_.w, -max_alpha_ * dt, max_alpha_ * dt);
    // The wheel limit is the motors' and holds even mid-ramp.
    const double out_wheel = std::fabs(output_.v) + std::fabs(output_.w) * half_track_;
    if (out_wheel > max_wheel_) {
      const double k = max_wheel_ / out_wheel;
      output_.v *= k;
      output_.w *= k;
    }
    return output_;
  }

  // Sets the ramp's starting point (after a quick stop the wheels are still).
  void reset(Twist2D current = {}) noexcept { output_ = current; }
  [[nodiscard]] Twist2D output() const noexcept { return output_; }
  [[nodiscard]] bool stopped() const noexcept { return output_.v == 0.0 && output_.w == 0.0; }

 private:
  Twist2D output_{};
  double max_v_ = 0.5;
  double max_w_ = 1.5;
  double max_a_ = 1.0;
  double max_alpha_ = 3.0;
  double max_wheel_ = 0.6;
  double half_track_ = 0.2;
};

}  // namespace nbvscout::base
