// Parameters of the simulated SICK LMS 2xx, with their SI units, and their
// one-time validation (at configuration, never per scan).
//
// The sensor model: a beam returns the range to the first wall along it,
// plus Gaussian noise; it returns nothing (NaN) outside the field of view,
// when no wall lies within max range, or when the measured range falls
// outside [min range, max range). At incidence beyond eta (the angle between
// the beam and the wall's normal, the paper's incidence limit) a return is
// dropped with the given probability and otherwise carries the larger
// grazing noise.
#pragma once

#include <cstdint>
#include <numbers>
#include <string_view>

namespace nbvscout::world {

struct LaserParams {
  double field_of_view_rad = std::numbers::pi;  // centred on the sensor's x axis
  double min_range_m = 0.0;                     // the paper's r
  double max_range_m = 8.0;                     // the paper's R (LMS 2xx mm mode: 8.18 m)
  double range_sigma_m = 0.01;                  // noise standard deviation
  double incidence_limit_rad = 60.0 * std::numbers::pi / 180.0;  // the paper's eta (config/sensing.yaml)
  double grazing_dropout_probability = 1.0;                      // beyond eta: share of beams lost
  double grazing_range_sigma_m = 0.05;                           // beyond eta: noise of the rest
  std::uint64_t seed = 1;                                        // noise generator seed
};

enum class [[nodiscard]] LaserParamError : std::uint8_t {
  kOk,
  kFieldOfView,
  kRanges,
  kSigma,
  kIncidence,
  kDropout,
};

[[nodiscard]] constexpr LaserParamError validate(const LaserParams& p) noexcept {
  if (!(p.field_of_view_rad > 0.0 && p.field_of_view_rad <= 2.0 * std::numbers::pi)) {
    return LaserParamError::kFieldOfView;
  }
  if (!(p.min_range_m >= 0.0 && p.max_range_m > p.min_range_m && p.max_range_m <= 1000.0)) {
    return LaserParamError::kRanges;
  }
  if (!(p.range_sigma_m >= 0.0 && p.range_sigma_m < 1.0 && p.grazing_range_sigma_m >= 0.0 &&
        p.grazing_range_sigma_m < 1.0)) {
    return LaserParamError::kSigma;
  }
  if (!(p.incidence_limit_rad > 0.0 && p.incidence_limit_rad <= std::numbers::pi / 2.0)) {
    return LaserParamError::kIncidence;
  }
  if (!(p.grazing_dropout_probability >= 0.0 && p.grazing_dropout_probability <= 1.0)) {
    return LaserParamError::kDropout;
  }
  return LaserParamError::kOk;
}

[[nodiscard]] constexpr std::string_view describe(LaserParamError e) noexcept {
  switch (e) {
    case LaserParamError::kOk:
      return "ok";
    case LaserParamError::kFieldOfView:
      return "laser.field_of_view_rad must be in (0, 2 pi] radians";
    case LaserParamError::kRanges:
      return "laser ranges must satisfy 0 <= min_range_m < max_range_m <= 1000 metres";
    case LaserParamError::kSigma:
      return "laser.range_sigma_m and laser.grazing_range_sigma_m must be in [0, 1) metres";
    case LaserParamError::kIncidence:
      return "laser.incidence_limit_rad must be in (0, pi/2] radians";
    case LaserParamError::kDropout:
      return "laser.grazing_dropout_probability must be in [0, 1]";
  }
  return "unknown";
}

}  // namespace nbvscout::world
