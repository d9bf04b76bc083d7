// Issue 7's promise about the local model, checked against a floor plan's
// ground truth: no unseen obstacle lies inside f. The shipped office map is
// scanned at many positions with the simulated LMS (grazing returns dropped,
// range noise), each scan is fitted and turned into a local model at the
// sensor's true pose, and no wall of the plan may lie inside f shrunk by
// kTolerance (range noise and the fit's error) -- for every single 180 deg
// scan (LocalModelBuilder::build), and for the one local model of the four
// scans of each 360 deg view (build_view), under the
// default sensor (R = 8 m, eta = 85 deg) and the paper's Figure 9 sensor
// (R = 2.75 m, eta = 50 deg). Not one local model may leak.
#include <gtest/gtest.h>

#include <polyclipping/clipper.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <limits>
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
    builder_ = LocalModelBuilder(params_.sensing, params_.local);
  }

  // Scan k of a view at `sensor` (true pose), fitted, and its local model.
  LocalModel scan_at(world::SimulatedLaser& laser, const core::Pose2& sensor, std::size_t k) {
    constexpr std::uint16_t kBeams = 361;
    core::Scan& scan = *scans_[k];
    scan.count = kBeams;
    scan.angle_min = static_cast<float>(-0.5 * std::numbers::pi);
    scan.angle_increment = static_cast<float>(std::numbers::pi / (kBeams - 1));
    laser.cast_regular(sensor, scan.angle_min, scan.angle_increment, std::span<float>(scan.range.data(), kBeams));
    fitter_->fit(scan, *fits_[k]);
    LocalModel m;
    builder_.build(scan, *fits_[k], m);
    return m;
  }

  // The deepest wall point of the plan inside `ring` (its distance to the
  // boundary, 0 if none), and where it is. Exact point-in-ring and point-to-edge
  // distances (an offset of the ring would be no judge: Clipper's miter
  // offset of a ring with a 180 deg needle can add a lobe outside it).
  double deepest_wall(const ClipperLib::Path& ring, core::Vec2 sensor, core::Vec2& where) const {
    double deepest = 0.0;
    const auto m = [](const ClipperLib::IntPoint& q) {
      return core::Vec2{static_cast<double>(q.X) / kMillimetresPerMetre, static_cast<double>(q.Y) / kMillimetresPerMetre};
    };
    for (const world::Segment& w : plan_->walls()) {
      const double len = core::norm(w.b - w.a);
      const auto steps = static_cast<int>(std::ceil(len / 0.01));
      for (int k = 0; k <= steps; ++k) {
        const core::Vec2 p = w.a + (static_cast<double>(k) / std::max(steps, 1)) * (w.b - w.a);
        if (core::norm(p - sensor) > params_.sensing.max_range_m) continue;  // f lies within R
        if (ClipperLib::PointInPolygon(to_mm(core::Vec2{p.x, p.y}), ring) != 1) continue;
        double depth = std::numeric_limits<double>::max();
        for (std::size_t i = 0; i < ring.size(); ++i) {
          const core::Vec2 a = m(ring[i]);
          const core::Vec2 d = m(ring[(i + 1) % ring.size()]) - a;
          const double l2 = core::dot(d, d);
          const double t = l2 > 0.0 ? std::clamp(core::dot(p - a, d) / l2, 0.0, 1.0) : 0.0;
          depth = std::min(depth, core::norm(p - (a + t * d)));
        }
        if (depth > deepest) {
          deepest = depth;
          where = p;
        }
      }
    }
    return deepest;
  }

  std::optional<world::FloorPlan> plan_;
  world::LaserParams laser_params_;
  LayoutParams params_;
  std::array<std::unique_ptr<core::Scan>, 4> scans_{std::make_unique<core::Scan>(), std::make_unique<core::Scan>(),
                                                   std::make_unique<core::Scan>(), std::make_unique<core::Scan>()};
  std::array<std::unique_ptr<fit::FitResult>, 4> fits_{std::make_unique<fit::FitResult>(), std::make_unique<fit::FitResult>(),
                                                       std::make_unique<fit::FitResult>(), std::make_unique<fit::FitResult>()};
  LocalModelBuilder builder_{params_.sensing, params_.local};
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
  int leaky_views = 0;
  int views = 0;
  double deepest = 0.0;
  double deepest_view = 0.0;
  double union_mm2 = 0.0;
  double view_mm2 = 0.0;
  std::ostringstream report;
  const auto check = [&](const LocalModel& m, const core::Pose2& sensor, core::Vec2 c, int& count, double& worst) {
    if (m.empty()) return;
    core::Vec2 where;
    const double depth = deepest_wall(to_world_ring(m, core::Pose2{sensor.x, sensor.y, sensor.theta}).path, c, where);
    worst = std::max(worst, depth);
    if (depth > kTolerance && ++count <= 5) {
      report << "\n  sensor (" << sensor.x << ", " << sensor.y << ", " << sensor.theta << "): wall point (" << where.x
             << ", " << where.y << ") " << depth << " m inside";
    }
  };
  while (positions < kPositions) {
    const core::Vec2 c{ux(rng), uy(rng)};
    if (!plan_->is_free(c) || plan_->index().touches(c, c, 0.25)) continue;
    ++positions;
    const double yaw = uyaw(rng);
    std::array<core::Pose2, 4> in_view{};
    ClipperLib::Clipper scans_union;
    for (std::size_t k = 0; k < 4; ++k) {
      const core::Pose2 sensor{c.x, c.y, yaw + 0.5 * std::numbers::pi * static_cast<double>(k)};
      const LocalModel m = scan_at(laser, sensor, k);
      check(m, sensor, c, leaky, deepest);
      if (!m.empty()) scans_union.AddPath(to_world_ring(m, core::Pose2{sensor.x, sensor.y, sensor.theta}).path, ClipperLib::ptSubject, true);
      in_view[k] = core::Pose2{0.0, 0.0, 0.5 * std::numbers::pi * static_cast<double>(k)};
    }
    const std::array<const core::Scan*, 4> scans{scans_[0].get(), scans_[1].get(), scans_[2].get(), scans_[3].get()};
    const std::array<const fit::FitResult*, 4> fits{fits_[0].get(), fits_[1].get(), fits_[2].get(), fits_[3].get()};
    LocalModel view;
    ASSERT_TRUE(builder_.build_view(scans, fits, in_view, view));
    ++views;
    check(view, core::Pose2{c.x, c.y, yaw}, c, leaky_views, deepest_view);
    ClipperLib::Paths u;
    scans_union.Execute(ClipperLib::ctUnion, u, ClipperLib::pftNonZero, ClipperLib::pftNonZero);
    for (const ClipperLib::Path& path : u) union_mm2 += ClipperLib::Area(path);
    if (!view.empty()) view_mm2 += ClipperLib::Area(to_world_ring(view, core::Pose2{c.x, c.y, yaw}).path);
  }
  // One profile round the view keeps nearly all of the union of its scans' f
  // (every reading bounds the whole circle, so it may be a little tighter
  // where scans overlap) and far more where the scans' fov edges saw nothing.
  std::printf("mean safe area per view: %.2f m2 (union of its four scans' f: %.2f m2)\n",
              view_mm2 / views / 1e6, union_mm2 / views / 1e6);
  EXPECT_GE(view_mm2, 0.98 * union_mm2);
  std::printf("deepest wall point inside f: %.4f m in a scan's, %.4f m in a view's (tolerance %.2f m)\n", deepest,
              deepest_view, kTolerance);
  EXPECT_EQ(leaky, 0) << "scans' local models with a wall inside f by more than " << kTolerance << " m (of "
                      << 4 * kPositions << "):" << report.str();
  EXPECT_EQ(leaky_views, 0) << "views' local models with a wall inside f by more than " << kTolerance << " m (of "
                            << views << "):" << report.str();
}

INSTANTIATE_TEST_SUITE_P(Sensors, GroundTruth,
                         ::testing::Values(Sensor{8.0, 85.0 * std::numbers::pi / 180.0},
                                           Sensor{2.75, 50.0 * std::numbers::pi / 180.0}));

}  // namespace
}  // namespace nbvscout::layout
