// Scan: one laser scan as the LMS protocol (onboard/sick) delivers it and the
// fitter (onboard/fit), the layout and the simulator read it: ranges in
// metres along regularly spaced bearings, in the sensor frame (REP-103: x
// forward, y left, bearings counter-clockwise from x). The LMS 2xx scans
// right to left, so beam 0 is the rightmost bearing (angle_min, -pi/2 for a
// 180 deg scan).
//
// Invalid beams (no echo, dazzle, overflow, NaN/negative input) hold NaN:
// they say nothing about their ray. A beam that saw no object within the
// sensor's range holds +inf, as in ROS REP-117 ("no object within range"):
// the LMS 2xx reports it as its own code (0x1FF7, "measured value greater
// than the maximum", onboard/sick/measured_values.hpp), and the simulator's
// laser and log replay report a reading at or beyond their maximum range so.
// It is not valid (no reading to fit or align), but it says the ray is free
// up to the sensing model's R, which is never longer than the laser's range.
// The link carries such beams as open sectors (offboard_link/local_model.hpp)
// and the base's rebuild of a local model restores them
// (offboard/explorer/link_model_adapter.hpp).
// Capacity is fixed: the largest LMS 2xx scan has 401 values (100 deg at
// 0.25 deg). Memory: 8 + 4 * N + 16 bytes (about 1.6 kB for kMaxBeams),
// preallocated; every call O(1).
#pragma once

#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>

namespace nbvscout::core {

inline constexpr std::size_t kMaxBeams = 401;

template <std::size_t N>
struct BasicScan {
  double stamp_s = 0.0;          // seconds
  float angle_min = 0.0F;        // radians, bearing of beam 0
  float angle_increment = 0.0F;  // radians, > 0 (counter-clockwise)
  std::uint16_t count = 0;       // beams in use, <= N
  std::array<float, N> range{};  // metres; NaN = invalid beam

  [[nodiscard]] static constexpr std::size_t capacity() noexcept { return N; }
  [[nodiscard]] double bearing(std::size_t i) const noexcept {
    return static_cast<double>(angle_min) + static_cast<double>(i) * angle_increment;
  }
  [[nodiscard]] bool valid(std::size_t i) const noexcept { return std::isfinite(range[i]); }
  [[nodiscard]] bool beyond(std::size_t i) const noexcept { return std::isinf(range[i]) && range[i] > 0.0F; }
};

using Scan = BasicScan<kMaxBeams>;

// A raw range as a scan holds it: NaN (invalid) when NaN, not positive or
// under min_valid_m; +inf (no object within range) at or beyond
// max_valid_m; else the range. Used by every scan source.
[[nodiscard]] inline float sanitize_range(double r, double min_valid_m, double max_valid_m) noexcept {
  if (std::isnan(r) || r <= 0.0 || r < min_valid_m) return std::nanf("");
  if (r >= max_valid_m) return std::numeric_limits<float>::infinity();
  return static_cast<float>(r);
}

}  // namespace nbvscout::core
