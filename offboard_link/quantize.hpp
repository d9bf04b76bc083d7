// Fixed-point quanta of the wire format and the checked conversions to them.
//
// Lengths travel in millimetres, angles in 1e-5 rad (10 urad), angular rates
// in 1e-5 rad/s, speeds in mm/s and times in microseconds: fine enough that
// the link adds nothing visible to a 2.5 cm polyline fit, coarse enough that
// typical values take 1-3 varint bytes. Each field has a bound; encoding a
// value beyond it (or NaN/inf) fails, and decoding a value beyond it fails
// too, so every accepted payload re-encodes to the same bytes. Bounds keep
// every field under 2e15 steps, where steps -> double -> steps is exact
// (relative error 2.2e-16 x 2e15 < 0.5 step).
//
// No memory; every call O(1).
#pragma once

#include <cmath>
#include <cstdint>

namespace nbvscout::link {

struct Quantum {
  double unit;     // SI value of one step
  double max_abs;  // largest |value| the field carries, SI
  [[nodiscard]] constexpr std::int64_t max_steps() const noexcept {
    return static_cast<std::int64_t>(max_abs / unit + 0.5);
  }
};

inline constexpr Quantum kLocalLength{0.001, 1000.0};       // vertices, sensor frame (m)
inline constexpr Quantum kOdometryLength{0.001, 1.0e6};     // odometry / waypoints (m)
inline constexpr Quantum kRange{0.001, 1000.0};             // ranges, sensor limits (m)
inline constexpr Quantum kAngle{1.0e-5, 1.0e4};             // radians (odometry may unwrap)
inline constexpr Quantum kAngularRate{1.0e-5, 100.0};       // rad/s
inline constexpr Quantum kSpeed{0.001, 100.0};              // m/s
inline constexpr Quantum kTime{1.0e-6, 2.0e9};              // s (monotonic, or Unix time to 2033)

// SI -> steps. False if `value` is not finite or beyond the bound.
[[nodiscard]] inline bool to_steps(double value, const Quantum& q, std::int64_t& steps) noexcept {
  if (!std::isfinite(value) || std::fabs(value) > q.max_abs) return false;
  steps = std::llround(value / q.unit);
  if (steps > q.max_steps()) steps = q.max_steps();
  if (steps < -q.max_steps()) steps = -q.max_steps();
  return true;
}

[[nodiscard]] constexpr bool steps_in_range(std::int64_t steps, const Quantum& q) noexcept {
  return steps <= q.max_steps() && steps >= -q.max_steps();
}

[[nodiscard]] constexpr double from_steps(std::int64_t steps, const Quantum& q) noexcept {
  return static_cast<double>(steps) * q.unit;
}

}  // namespace nbvscout::link
