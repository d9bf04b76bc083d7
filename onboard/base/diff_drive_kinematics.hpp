// DiffDriveKinematics: the differential-drive model between the body twist
// (v, w) and the two wheels' surface speeds, and between wheel motion and
// the drives' encoder counts.
//
//   v_left = v - w * track / 2,   v_right = v + w * track / 2
//   counts per metre = counts_per_rev * gear_ratio / (2 * pi * wheel_radius)
// A drive mounted mirrored (inverted) turns the other way for the same wheel
// motion, so its counts change sign.
//
// Memory: 32 bytes. Complexity: O(1) per call.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numbers>

#include "onboard/base/base_config.hpp"
#include "onboard/base/twist2d.hpp"

namespace nbvscout::base {

struct WheelSpeeds {
  double left = 0.0;   // m/s
  double right = 0.0;  // m/s
};

class DiffDriveKinematics {
 public:
  void configure(const BaseConfig& c) noexcept {
    track_ = c.track_width_m;
    counts_per_m_ = c.counts_per_rev * c.gear_ratio / (2.0 * std::numbers::pi * c.wheel_radius_m);
  }

  [[nodiscard]] WheelSpeeds wheels(Twist2D t) const noexcept {
    return {t.v - t.w * track_ / 2.0, t.v + t.w * track_ / 2.0};
  }
  [[nodiscard]] Twist2D body(WheelSpeeds s) const noexcept {
    return {(s.left + s.right) / 2.0, (s.right - s.left) / track_};
  }

  // Wheel surface speed (m/s) to a drive's target velocity (counts/s), rounded
  // and saturated to int32.
  [[nodiscard]] std::int32_t to_drive_velocity(double wheel_mps, bool inverted) const noexcept {
    const double c = std::round(wheel_mps * counts_per_m_ * (inverted ? -1.0 : 1.0));
    constexpr double kMax = static_cast<double>(std::numeric_limits<std::int32_t>::max());
    return static_cast<std::int32_t>(std::clamp(c, -kMax, kMax));
  }
  // A drive's count delta (or counts/s) to wheel travel (m, or m/s).
  [[nodiscard]] double to_wheel(double counts, bool inverted) const noexcept {
    return counts / counts_per_m_ * (inverted ? -1.0 : 1.0);
  }
  [[nodiscard]] double counts_per_metre() const noexcept { return counts_per_m_; }
  [[nodiscard]] double track() const noexcept { return track_; }

 private:
  double track_ = 0.4;
  double counts_per_m_ = 1.0;
};

}  // namespace nbvscout::base
