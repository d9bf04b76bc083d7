// Test helper: a polygonal scene of wall segments, ray cast into core::Scan
// readings the way a SICK LMS would see it (nearest hit per beam, optional
// Gaussian range noise, no return beyond max range), then fitted by the
// onboard ScanFitter and turned into a local model.
#pragma once

#include <memory>
#include <random>
#include <vector>

#include "core/pose2.hpp"
#include "core/scan.hpp"
#include "core/vec2.hpp"
#include "offboard/layout/layout_params.hpp"
#include "offboard/layout/local_model.hpp"
#include "offboard/layout/local_model_builder.hpp"
#include "onboard/fit/scan_fitter.hpp"

namespace nbvscout::layout::test {

struct Wall {
  core::Vec2 a;
  core::Vec2 b;
};

struct Scene {
  std::vector<Wall> walls;
  void box(core::Vec2 lo, core::Vec2 hi) {  // a closed rectangle
    walls.push_back({lo, {hi.x, lo.y}});
    walls.push_back({{hi.x, lo.y}, hi});
    walls.push_back({hi, {lo.x, hi.y}});
    walls.push_back({{lo.x, hi.y}, lo});
  }
};

// An 8 m x 5 m room with a pillar and a partition: every direction constrained.
inline Scene room_with_features() {
  Scene s;
  s.box({-3.0, -2.0}, {5.0, 3.0});
  s.box({1.0, 0.8}, {1.6, 1.4});                // a pillar
  s.walls.push_back({{3.0, -2.0}, {3.0, -1.0}});  // a partition
  s.walls.push_back({{3.0, -1.0}, {3.3, -1.0}});
  return s;
}

// Two parallel walls 2 m apart along x, longer than any range: x is degenerate.
inline Scene long_corridor() {
  Scene s;
  s.walls.push_back({{-30.0, -1.0}, {30.0, -1.0}});
  s.walls.push_back({{30.0, 1.0}, {-30.0, 1.0}});
  return s;
}

struct ScanSpec {
  std::size_t beams = 181;
  double fov_rad = 180.0 * kDegree;
  double max_range_m = 50.0;
  double noise_sigma_m = 0.0;
  // Beams that meet no wall within max_range_m: +inf (no object within
  // range, as the LMS reports it: core/scan.hpp), or NaN when false (a
  // sensor that says nothing there).
  bool beyond_range_reads_inf = true;
};

inline core::Scan cast(const Scene& scene, const core::Pose2& sensor, const ScanSpec& spec = {}, std::mt19937* rng = nullptr) {
  core::Scan s;
  s.count = static_cast<std::uint16_t>(spec.beams);
  s.angle_min = static_cast<float>(-0.5 * spec.fov_rad);
  s.angle_increment = static_cast<float>(spec.fov_rad / static_cast<double>(spec.beams - 1));
  std::normal_distribution<double> noise(0.0, spec.noise_sigma_m > 0.0 ? spec.noise_sigma_m : 1.0);
  for (std::size_t i = 0; i < spec.beams; ++i) {
    const core::Vec2 dir = sensor.rotate(core::polar(1.0, s.bearing(i)));
    const core::Vec2 o = sensor.translation();
    double best = spec.max_range_m;
    for (const Wall& w : scene.walls) {
      const core::Vec2 e = w.b - w.a;
      const double den = cross(dir, e);
      if (std::abs(den) < 1e-12) continue;
      const double t = cross(w.a - o, e) / den;
      const double u = cross(w.a - o, dir) / den;
      if (t > 1e-9 && u >= 0.0 && u <= 1.0) best = std::min(best, t);
    }
    if (best < spec.max_range_m && spec.noise_sigma_m > 0.0 && rng != nullptr) best += noise(*rng);
    s.range[i] = core::sanitize_range(best, 0.0, spec.max_range_m);
    if (!spec.beyond_range_reads_inf && s.beyond(i)) s.range[i] = std::nanf("");
  }
  return s;
}

// Fits `scan` with the onboard fitter and builds the local model.
inline LocalModel local_model(const core::Scan& scan, const LayoutParams& params) {
  auto fitter = std::make_unique<fit::ScanFitter>(fit::FitParams{});
  auto result = std::make_unique<fit::FitResult>();
  fitter->fit(scan, *result);
  LocalModel m;
  LocalModelBuilder builder(params.sensing, params.local);
  builder.build(scan, *result, m);
  return m;
}

// Ray casts, fits with the onboard fitter and builds the local model.
inline LocalModel local_model(const Scene& scene, const core::Pose2& sensor, const LayoutParams& params,
                              const ScanSpec& spec = {}, std::mt19937* rng = nullptr) {
  return local_model(cast(scene, sensor, spec, rng), params);
}

}  // namespace nbvscout::layout::test
