// bench_world: the world simulator's speed on the shared floor plans.
//   BM_Scan361/<map>/<R>: one 361-beam, 180 deg scan at 0.5 deg (the LMS
//     2xx's densest 180 deg mode) with noise and the incidence model, from
//     256 random poses in the reachable area, cycled; R = 8 m (mm mode) or
//     80 m (cm mode). Reported per scan, with the scans per second one core
//     sustains and how many times faster than the LMS's 75 Hz that is.
//   BM_RobotStep/<map>: one 20 ms drive step of the 0.25 m disc with its
//     swept-disc collision check.
//   BM_LoadMap/<map>: reading, tracing and indexing the map.
// frieburg is the largest map (100 m x 90 m), hospital_section the one with
// the most walls.
#include <benchmark/benchmark.h>

#include <filesystem>
#include <memory>
#include <numbers>
#include <random>
#include <string>
#include <vector>

#include "sim/world/diff_drive_robot.hpp"
#include "sim/world/floor_plan.hpp"
#include "sim/world/reachable_area.hpp"
#include "sim/world/simulated_laser.hpp"

namespace {

using namespace nbvscout::world;
namespace fs = std::filesystem;
constexpr double kRadius = 0.25;

fs::path map_path(const std::string& rel) {
  if (rel.rfind("office", 0) == 0) return fs::path(NBVSCOUT_SOURCE_DIR) / "sim/world/maps" / rel;
  return fs::path(NBVSCOUT_DATA_DIR) / "maps" / rel;
}

struct Scene {
  FloorPlan plan;
  std::vector<nbvscout::core::Pose2> poses;
};

std::unique_ptr<Scene> load(const std::string& rel, std::string& error) {
  auto plan = FloorPlan::load(map_path(rel), MapLoadParams{}, error);
  if (!plan) return nullptr;
  auto scene = std::make_unique<Scene>();
  scene->plan = std::move(*plan);
  const auto start = suggest_start(scene->plan, kRadius);
  if (!start) {
    error = "no start";
    return nullptr;
  }
  const auto area = ReachableArea::compute(scene->plan, *start, kRadius, error);
  if (!area) return nullptr;
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> ux(scene->plan.min_corner().x, scene->plan.max_corner().x);
  std::uniform_real_distribution<double> uy(scene->plan.min_corner().y, scene->plan.max_corner().y);
  std::uniform_real_distribution<double> uyaw(-std::numbers::pi, std::numbers::pi);
  for (int tries = 0; scene->poses.size() < 256 && tries < 1000000; ++tries) {
    const nbvscout::core::Vec2 q{ux(rng), uy(rng)};
    if (area->contains(q) && !scene->plan.index().touches(q, q, kRadius)) scene->poses.push_back({q.x, q.y, uyaw(rng)});
  }
  return scene;
}

void BM_Scan361(benchmark::State& state, const std::string& rel, double max_range) {
  std::string error;
  const auto scene = load(rel, error);
  if (!scene) {
    state.SkipWithError((rel + ": " + error).c_str());
    return;
  }
  LaserParams p;
  p.max_range_m = max_range;
  SimulatedLaser laser(scene->plan.index(), p);
  std::vector<float> ranges(361);
  std::size_t i = 0;
  for (auto _ : state) {
    laser.cast_regular(scene->poses[i], -std::numbers::pi / 2, std::numbers::pi / 360, ranges);
    benchmark::DoNotOptimize(ranges.data());
    i = (i + 1) % scene->poses.size();
  }
  const double scans = static_cast<double>(state.iterations());
  state.counters["scans_per_s"] = benchmark::Counter(scans, benchmark::Counter::kIsRate);
  state.counters["x_realtime_75Hz"] = benchmark::Counter(scans / 75.0, benchmark::Counter::kIsRate);
  state.counters["returns_pct"] =
      100.0 * static_cast<double>(laser.counters().returns) / static_cast<double>(laser.counters().beams);
  state.counters["walls"] = static_cast<double>(scene->plan.wall_count());
}

void BM_RobotStep(benchmark::State& state, const std::string& rel) {
  std::string error;
  const auto scene = load(rel, error);
  if (!scene) {
    state.SkipWithError((rel + ": " + error).c_str());
    return;
  }
  DiffDriveRobot robot(scene->plan, kRadius);
  std::size_t i = 0;
  std::size_t collisions = 0;
  for (auto _ : state) {
    if (i % 50 == 0 && robot.place(scene->poses[(i / 50) % scene->poses.size()]) != PlaceStatus::kOk) {
      state.SkipWithError("bad pose");
      return;
    }
    collisions += robot.step(0.5, 0.3, 0.02) == MoveStatus::kCollision ? 1U : 0U;
    ++i;
  }
  state.counters["collision_pct"] = 100.0 * static_cast<double>(collisions) / static_cast<double>(state.iterations());
}

void BM_LoadMap(benchmark::State& state, const std::string& rel) {
  std::size_t walls = 0;
  for (auto _ : state) {
    std::string error;
    const auto plan = FloorPlan::load(map_path(rel), MapLoadParams{}, error);
    if (!plan) {
      state.SkipWithError((rel + ": " + error).c_str());
      return;
    }
    walls = plan->wall_count();
  }
  state.counters["walls"] = static_cast<double>(walls);
}

const std::vector<std::string> kMaps{"stage/frieburg.yaml", "stage/hospital_section.yaml",
                                     "explore-bench/room_with_corner.yaml", "office.yaml"};

[[maybe_unused]] const bool kRegistered = [] {
  for (const std::string& m : kMaps) {
    const std::string name = fs::path(m).stem().string();
    for (const double r : {8.0, 80.0}) {
      benchmark::RegisterBenchmark(("BM_Scan361/" + name + "/R" + std::to_string(static_cast<int>(r))).c_str(),
                                   BM_Scan361, m, r)
          ->Unit(benchmark::kMicrosecond);
    }
    benchmark::RegisterBenchmark(("BM_RobotStep/" + name).c_str(), BM_RobotStep, m)->Unit(benchmark::kMicrosecond);
    benchmark::RegisterBenchmark(("BM_LoadMap/" + name).c_str(), BM_LoadMap, m)->Unit(benchmark::kMillisecond);
  }
  return true;
}();

}  // namespace

BENCHMARK_MAIN();
