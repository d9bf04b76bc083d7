#include "sim/world/simulated_laser.hpp"

#include <cmath>
#include <limits>
#include <numbers>

#include "core/angle.hpp"
namespace nbvscout::world {

namespace {

constexpr float kNoReturn = std::numeric_limits<float>::quiet_NaN();
constexpr float kBeyondRange = std::numeric_limits<float>::infinity();
// Scans store bearings as float: the edge beams of a 180 deg scan lie up to
// about 5e-8 rad outside the field of view and must still be cast.
constexpr double kFovToleranceRad = 1e-6;

bool finite(const core::Pose2& p) noexcept { return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.theta); }

}  // namespace

SimulatedLaser::SimulatedLaser(const WallIndex& walls, const LaserParams& params) noexcept
    : walls_(walls), params_(params), cos_incidence_limit_(std::cos(params.incidence_limit_rad)), rng_(params.seed) {}

double SimulatedLaser::uniform() noexcept {
  // 53 random bits to [0, 1): std::generate_canonical without its
  // implementation-defined rounding.
  return static_cast<double>(rng_() >> 11) * 0x1.0p-53;
}

double SimulatedLaser::gaussian() noexcept {
  // Box-Muller from two uniforms: the same sequence on every standard library.
  const double u1 = 1.0 - uniform();  // (0, 1]
  const double u2 = uniform();
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * std::numbers::pi * u2);
}

RayHit SimulatedLaser::exact(const core::Pose2& sensor, double bearing) const noexcept {
  const double a = sensor.theta + bearing;
  return walls_.raycast({sensor.x, sensor.y}, {std::cos(a), std::sin(a)}, params_.max_range_m);
}

float SimulatedLaser::beam(const core::Pose2& sensor, double bearing) noexcept {
  ++counters_.beams;
  if (std::abs(core::wrap_angle_half_open(bearing)) > 0.5 * params_.field_of_view_rad + kFovToleranceRad) {
    ++counters_.outside_fov;
    return kNoReturn;
  }
  const RayHit hit = exact(sensor, bearing);
  if (!hit.hit) {
    ++counters_.beyond_range;
    return kBeyondRange;
  }
  double sigma = params_.range_sigma_m;
  if (hit.cos_incidence < cos_incidence_limit_) {
    if (params_.grazing_dropout_probability > 0.0 && uniform() < params_.grazing_dropout_probability) {
      ++counters_.grazing_dropouts;
      return kNoReturn;
    }
    ++counters_.grazing_returns;
    sigma = params_.grazing_range_sigma_m;
  }
  const double r = sigma > 0.0 ? hit.range + sigma * gaussian() : hit.range;
  if (r >= params_.max_range_m) {
    ++counters_.beyond_range;
    return kBeyondRange;
  }
  if (r < params_.min_range_m || r <= 0.0) {
    ++counters_.no_return;
    return kNoReturn;
  }
  ++counters_.returns;
  return static_cast<float>(r);
}

void SimulatedLaser::cast(const core::Pose2& sensor, std::span<const double> bearings, std::span<float> ranges) noexcept {
  if (bearings.size() != ranges.size() || !finite(sensor)) {
    ++counters_.bad_calls;
    for (float& r : ranges) r = kNoReturn;
    return;
  }
  for (std::size_t i = 0; i < bearings.size(); ++i) {
    ranges[i] = std::isfinite(bearings[i]) ? beam(sensor, bearings[i]) : kNoReturn;
  }
}

void SimulatedLaser::cast_regular(const core::Pose2& sensor, double angle_min, double angle_increment,
                                  std::span<float> ranges) noexcept {
  if (!finite(sensor) || !std::isfinite(angle_min) || !std::isfinite(angle_increment)) {
    ++counters_.bad_calls;
    for (float& r : ranges) r = kNoReturn;
    return;
  }
  for (std::size_t i = 0; i < ranges.size(); ++i) {
    ranges[i] = beam(sensor, angle_min + static_cast<double>(i) * angle_increment);
  }
}

}  // namespace nbvscout::world
