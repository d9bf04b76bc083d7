// The 11 floor plans of ../shared/data/maps: each loads, its traced free
// area agrees with the raster's free cells, a 0.25 m robot has a start with
// a reachable area, and noise-free scans from random reachable poses agree
// with a ray march through the raster itself (the traced walls lie where the
// bitmap's walls are). Prints walls, free and reachable area per map.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <numbers>
#include <random>
#include <string>
#include <vector>

#include "sim/world/floor_plan.hpp"
#include "sim/world/houseexpo_map.hpp"
#include "sim/world/reachable_area.hpp"
#include "sim/world/ros_map.hpp"
#include "sim/world/simulated_laser.hpp"

namespace nbvscout::world {
namespace {

namespace fs = std::filesystem;
constexpr double kRobotRadius = 0.25;
constexpr double kMaxRange = 30.0;

// First non-free cell along the ray, marching a fifth of a cell at a time.
double march(const OccupancyGrid& g, core::Vec2 o, double angle, double max_range) {
  const double c = std::cos(g.origin().theta);
  const double s = std::sin(g.origin().theta);
  const double step = 0.2 * g.resolution();
  for (double t = 0.0; t <= max_range; t += step) {
    const double x = o.x + t * std::cos(angle) - g.origin().x;
    const double y = o.y + t * std::sin(angle) - g.origin().y;
    const double u = (c * x + s * y) / g.resolution();
    const double v = (-s * x + c * y) / g.resolution();
    if (!g.free(static_cast<int>(std::floor(u)), static_cast<int>(std::floor(v)))) return t;
  }
  return std::nan("");
}

class SharedMap : public ::testing::TestWithParam<std::string> {};

TEST_P(SharedMap, LoadsTracesAndAgreesWithItsRaster) {
  const fs::path path = fs::path(NBVSCOUT_DATA_DIR) / "maps" / GetParam();
  if (!fs::exists(path)) GTEST_SKIP() << "no map " << path << " (reference data missing)";
  const MapLoadParams params;
  std::string error;
  const auto plan = FloorPlan::load(path, params, error);
  ASSERT_TRUE(plan) << error;
  const auto grid = path.extension() == ".json" ? load_houseexpo(path, params.houseexpo_resolution_m, error)
                                                : load_ros_map(path, error);
  ASSERT_TRUE(grid) << error;
  EXPECT_GT(plan->wall_count(), 3U);
  EXPECT_NEAR(plan->free_area_m2(), plan->raster_free_area_m2(), 0.01 * plan->raster_free_area_m2());

  const auto start = suggest_start(*plan, kRobotRadius);
  ASSERT_TRUE(start);
  const auto area = ReachableArea::compute(*plan, *start, kRobotRadius, error);
  ASSERT_TRUE(area) << error;
  EXPECT_GT(area->area_m2(), 0.05 * plan->free_area_m2());
  EXPECT_LE(area->area_m2(), plan->free_area_m2() + 1e-6);
  // Clipper rounds intersection points to the millimetre: 1e-4 of slack.
  EXPECT_NEAR(area->fraction_inside(plan->rings()), 1.0, 1e-4);

  LaserParams p;
  p.range_sigma_m = 0.0;
  p.max_range_m = kMaxRange;
  p.field_of_view_rad = 2.0 * std::numbers::pi;
  SimulatedLaser laser(plan->index(), p);
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> ux(plan->min_corner().x, plan->max_corner().x);
  std::uniform_real_distribution<double> uy(plan->min_corner().y, plan->max_corner().y);
  const double tolerance = 2.0 * grid->resolution();
  std::size_t compared = 0;
  std::size_t agree = 0;
  std::size_t both_miss = 0;
  int poses = 0;
  for (int tries = 0; poses < 20 && tries < 100000; ++tries) {
    const core::Vec2 q{ux(rng), uy(rng)};
    if (!area->contains(q) || plan->index().touches(q, q, kRobotRadius)) continue;
    ++poses;
    for (int i = 0; i < 360; ++i) {
      const double bearing = -std::numbers::pi + i * std::numbers::pi / 180.0;
      const RayHit hit = laser.exact({q.x, q.y, 0.0}, bearing);
      const double marched = march(*grid, q, bearing, kMaxRange);
      if (!hit.hit && std::isnan(marched)) {
        ++both_miss;
        continue;
      }
      ++compared;
      if (hit.hit && !std::isnan(marched) && std::abs(hit.range - marched) <= tolerance) ++agree;
    }
  }
  ASSERT_EQ(poses, 20);
  const double share = compared > 0 ? static_cast<double>(agree) / static_cast<double>(compared) : 0.0;
  std::printf("[map] %-36s walls %5zu rings %3zu free %8.2f m2 (raster %8.2f) reachable %8.2f m2 from (%.2f, %.2f);"
              " beams within %.2f m of the raster: %.2f%% of %zu\n",
              GetParam().c_str(), plan->wall_count(), plan->rings().size(), plan->free_area_m2(),
              plan->raster_free_area_m2(), area->area_m2(), start->x, start->y, tolerance, 100.0 * share, compared);
  RecordProperty("walls", static_cast<int>(plan->wall_count()));
  RecordProperty("free_area_m2", std::to_string(plan->free_area_m2()));
  RecordProperty("reachable_area_m2", std::to_string(area->area_m2()));
  EXPECT_GE(share, 0.97);
  EXPECT_LE(both_miss, compared / 10);
}

INSTANTIATE_TEST_SUITE_P(
    Maps, SharedMap,
    ::testing::Values("explore-bench/corner.yaml", "explore-bench/corridor.yaml", "explore-bench/loop.yaml",
                      "explore-bench/loop_with_corridor.yaml", "explore-bench/room.yaml",
                      "explore-bench/room_with_corner.yaml", "stage/frieburg.yaml", "stage/hospital_section.yaml",
                      "stage/simple_rooms.yaml", "houseexpo/0004d52d1aeeb8ae6de39d6bd993e992.json",
                      "houseexpo/0a1b29dba355df2ab02630133187bfab.json"),
    [](const ::testing::TestParamInfo<std::string>& param) {
      std::string name = fs::path(param.param).stem().string();
      for (char& c : name) {
        if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
      }
      return name.substr(0, 24);
    });

}  // namespace
}  // namespace nbvscout::world
