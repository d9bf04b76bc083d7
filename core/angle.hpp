// Angle wrapping, radians (REP-103: counter-clockwise positive). The one
// place the project folds an angle back into one turn; every folder uses it
// instead of a local std::remainder or std::fmod.
//
// wrap_angle: [-pi, pi] by std::remainder (an odd multiple of pi may give
// either end); the layout, the base's path follower and the NBV code compare
// bearings with it. wrap_angle_half_open: (-pi, pi], for values that are
// reported or cast from (the simulator's yaw, a beam's world bearing).
// wrap_angle_positive: [0, 2 pi), for binning angles. wrap_angle_fast:
// (-pi, pi] by adding or subtracting whole turns, cheaper than std::remainder
// for arguments within a few turns (the layout's model aligner, per match).
//
// Memory: none. Complexity: O(1).
#pragma once

#include <cmath>
#include <numbers>

namespace nbvscout::core {

inline constexpr double kTwoPi = 2.0 * std::numbers::pi;

[[nodiscard]] inline double wrap_angle(double a) noexcept { return std::remainder(a, kTwoPi); }

[[nodiscard]] inline double wrap_angle_half_open(double a) noexcept {
  a = std::remainder(a, kTwoPi);
  return a <= -std::numbers::pi ? a + kTwoPi : a;
}

[[nodiscard]] inline double wrap_angle_positive(double a) noexcept {
  a = std::fmod(a, kTwoPi);
  return a < 0.0 ? a + kTwoPi : a;
}

[[nodiscard]] inline double wrap_angle_fast(double a) noexcept {
  while (a > std::numbers::pi) a -= kTwoPi;
  while (a <= -std::numbers::pi) a += kTwoPi;
  return a;
}

}  // namespace nbvscout::core
