// Hand-made scenes for fitter tests: walls as segments, a ray caster, and an
// optional deterministic range noise.
#pragma once

#include <cmath>
#include <limits>
#include <numbers>
#include <random>
#include <vector>

#include "core/scan.hpp"

namespace nbvscout::fit::testing {

struct Wall {
  double ax, ay, bx, by;
};

// Distance along the ray at `bearing` to the nearest wall, or +inf.
inline double cast(const std::vector<Wall>& walls, double bearing) {
  const double dx = std::cos(bearing);
  const double dy = std::sin(bearing);
  double best = std::numeric_limits<double>::infinity();
  for (const Wall& w : walls) {
    const double ex = w.bx - w.ax;
    const double ey = w.by - w.ay;
    const double den = dx * ey - dy * ex;
    if (std::abs(den) < 1e-12) continue;
    const double t = (w.ax * ey - w.ay * ex) / den;  // along the ray
    const double s = (w.ax * dy - w.ay * dx) / den;  // along the wall
    if (t > 0.0 && s >= 0.0 && s <= 1.0) best = std::min(best, t);
  }
  return best;
}

template <std::size_t N = core::kMaxBeams>
core::BasicScan<N> make_scan(const std::vector<Wall>& walls, std::size_t beams, double noise_sigma = 0.0,
                       unsigned seed = 1) {
  core::BasicScan<N> scan;
  scan.count = static_cast<std::uint16_t>(beams);
  scan.angle_min = static_cast<float>(-std::numbers::pi / 2.0);
  scan.angle_increment = static_cast<float>(std::numbers::pi / static_cast<double>(beams - 1));
  std::mt19937 rng(seed);
  std::normal_distribution<double> noise(0.0, noise_sigma > 0.0 ? noise_sigma : 1.0);
  for (std::size_t i = 0; i < beams; ++i) {
    double r = cast(walls, scan.bearing(i));
    if (noise_sigma > 0.0 && std::isfinite(r)) r += noise(rng);
    scan.range[i] = core::sanitize_range(r, 0.0, 80.0);
  }
  return scan;
}

}  // namespace nbvscout::fit::testing
