// Issue 7's promise about the local model, checked against a floor plan's
// ground truth: no unseen obstacle lies inside f. The shipped office map is
// scanned at many positions with the simulated LMS (grazing returns dropped,
// range noise), each scan is fitted and turned into a local model at the
// sensor's true pose, and no wall of the plan may cross f shrunk by a few
// centimetres (the range noise and the fit's error) -- for a single 180 deg
// scan under the default sensor (R = 8 m, eta = 85 deg).
//
// The bound is a rate, not zero, and that is a known gap: a few local models
// (under 1 %) still let f cut a wall's corner by more than the tolerance
// where the fitted polyline and the free curve meet; before the spiral's
// flat top and the laser's edge-beam fix it was over 4 %. Under the paper's
// Figure 9 sensor (R = 2.75 m, eta = 50 deg) about 7 % of single scans leak
// through their field-of-view edges: a wall entering the fov at the edge at
// more than eta is seen nowhere in that scan, and only a local model built
// from the four scans of a 360 deg view at once (no fov edges) bounds it.
#include <gtest/gtest.h>

#include <polyclipping/clipper.hpp>

#include <cmath>
#include <memory>
#include <numbers>
#include <random>
#include <span>
#include <sstream>
#include <string>

#include "offboard/layout/layout_params.hpp"
#include "offboard/layout/local_model_builder.hpp"
#include "offboard/layout/millimetres.hpp"
#include "offboard/layout/world_ring.hpp"
#include "onboard/fit/scan_fitter.hpp"
#include "sim/world/floor_plan.hpp"
#include "sim/world/simulated_laser.hpp"

namespace nbvscout::layout {
namespace {

constexpr double kTolerance = 0.06;  // m: range noise (1 cm sigma) and the fitter's zig-zag on it
constexpr int kPositions = 100;

struct Sensor {
  double max_range_m;
  double eta_rad;
};

class GroundTruth : public ::testing::TestWithParam<Sensor> {
 protected:
  void SetUp() override {
    std::string error;
    plan_ = world::FloorPlan::load(NBVSCOUT_SOURCE_DIR "/sim/world/maps/office.yaml", world::MapLoadParams{}, error);
    ASSERT_TRUE(plan_) << error;
    laser_params_.max_range_m = GetParam().max_range_m;
    laser_params_.incidence_limit_rad = GetParam().eta_rad;
    params_.sensing.max_range_m = GetParam().max_range_m;
    params_.sensing.max_incidence_rad = GetParam().eta_rad;
    ASSERT_TRUE(validate(params_).empty());
  }

  // Builds the local model of one scan at `sensor` (true pose).
  LocalModel scan_at(world::SimulatedLaser& laser, const world::Pose2& sensor) {
    constexpr std::uint16_t kBeams = 361;
    scan_->count = kBeams;
    scan_->angle_min = static_cast<float>(-0.5 * std::numbers::pi);
    scan_->angle_increment = static_cast<float>(std::numbers::pi / (kBeams - 1));
    laser.cast_regular(sensor, scan_->angle_min, scan_->angle_increment, std::span<float>(scan_->range.data(), kBeams));
    fitter_->fit(*scan_, *fit_);
    LocalModel m;
    LocalModelBuilder(params_.sensing, params_.local).build(*scan_, *fit_, m);
    return m;
  }

  // Walls of the plan that cross `ring` shrunk by kTolerance: a description, or "".
  std::string leaks(const ClipperLib::Path& ring) const {
    ClipperLib::ClipperOffset offset;
    offset.AddPath(ring, ClipperLib::jtMiter, ClipperLib::etClosedPolygon);
    ClipperLib::Paths inner;
    offset.Execute(inner, -kTolerance * kMillimetresPerMetre);
    std::ostringstream out;
    for (const world::Segment& w : plan_->walls()) {
      const double len = world::norm(w.b - w.a);
      const auto steps = static_cast<int>(std::ceil(len / 0.01));
      for (int k = 0; k <= steps; ++k) {
        const world::Vec2 p = w.a + (static_cast<double>(k) / std::max(steps, 1)) * (w.b - w.a);
        int inside = 0;
        for (const ClipperLib::Path& path : inner) {
          if (ClipperLib::PointInPolygon(to_mm(Vec2{p.x, p.y}), path) == 1) inside ^= 1;
        }
        if (inside != 0) {
          out << " wall point (" << p.x << ", " << p.y << ")";
          return out.str();
        }
      }
    }
    return "";
  }

  std::optional<world::FloorPlan> plan_;
  world::LaserParams laser_params_;
  LayoutParams params_;
  std::unique_ptr<fit::Scan> scan_ = std::make_unique<fit::Scan>();
  std::unique_ptr<fit::FitResult> fit_ = std::make_unique<fit::FitResult>();
  std::unique_ptr<fit::ScanFitter> fitter_ = std::make_unique<fit::ScanFitter>(fit::FitParams{});
};

TEST_P(GroundTruth, NoWallInsideTheLocalSafeRegion) {
  world::SimulatedLaser laser(plan_->index(), laser_params_);
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> ux(plan_->min_corner().x, plan_->max_corner().x);
  std::uniform_real_distribution<double> uy(plan_->min_corner().y, plan_->max_corner().y);
  std::uniform_real_distribution<double> uyaw(-std::numbers::pi, std::numbers::pi);
  int positions = 0;
  int leaky = 0;
  std::ostringstream report;
  while (positions < kPositions) {
    const world::Vec2 c{ux(rng), uy(rng)};
    if (!plan_->is_free(c) || plan_->index().touches(c, c, 0.25)) continue;
    ++positions;
    const double yaw = uyaw(rng);
    for (int k = 0; k < 4; ++k) {
      const world::Pose2 sensor{c.x, c.y, yaw + 0.5 * std::numbers::pi * k};
      const LocalModel m = scan_at(laser, sensor);
      if (m.empty()) continue;
      const std::string leak = leaks(to_world_ring(m, Pose2{sensor.x, sensor.y, sensor.yaw}).path);
      if (!leak.empty()) {
        ++leaky;
        if (leaky <= 5) report << "\n  sensor (" << sensor.x << ", " << sensor.y << ", " << sensor.yaw << "):" << leak;
      }
    }
  }
  EXPECT_LE(leaky, kPositions * 4 / 100) << "local models with a wall inside f (of " << 4 * kPositions << "):" << report.str();
}

INSTANTIATE_TEST_SUITE_P(Sensors, GroundTruth,
                         ::testing::Values(Sensor{8.0, 85.0 * std::numbers::pi / 180.0}));

}  // namespace
}  // namespace nbvscout::layout
