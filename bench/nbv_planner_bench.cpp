// One next-best-view planning step (NbvPlanner::plan) on a building-size
// model. The model is built by `nbvscout-bench-explore` itself (the
// production loop: simulated robot, onboard fitter, ExplorationSession) on a floor plan, run
// for `views` 360 deg views with the nbv strategy and stopped before the
// next plan; that F, robot position and visited set are then planned on
// again and again, each iteration with a fresh planner (so nothing is
// cached from the previous iteration) and its own sampler seed. Only plan()
// is timed (manual time). Counters: the mean, p95 and max of the step in
// ms over the iterations, F's edges, the visibility graph's nodes and the
// candidates drawn and kept. Maps: the repository's office and, from
// NBVSCOUT_DATA_DIR, hospital_section (the largest stage map).
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <filesystem>
#include <map>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "sim/explore_bench/bench_explore.hpp"
#include "offboard/nbv/nbv_planner.hpp"

namespace {

namespace cli = nbvscout::explore_bench;
namespace nbv = nbvscout::nbv;

std::filesystem::path map_path(std::int64_t map) {
  if (map == 0) return std::filesystem::path(NBVSCOUT_SOURCE_DIR) / "sim/world/maps/office.yaml";
  return std::filesystem::path(NBVSCOUT_DATA_DIR) / "maps/stage/hospital_section.yaml";
}

// The model after `views` views, built once per (map, views).
const cli::BenchExploreSummary* model(std::int64_t map, std::int64_t views) {
  static std::map<std::pair<std::int64_t, std::int64_t>, cli::BenchExploreSummary> cache;
  const auto key = std::make_pair(map, views);
  if (const auto it = cache.find(key); it != cache.end()) return &it->second;
  cli::BenchExploreOptions o;
  o.map = map_path(map);
  if (!std::filesystem::exists(o.map)) return nullptr;
  o.strategy = "nbv";
  o.max_views = static_cast<std::uint32_t>(views);
  std::ostringstream log;
  cli::BenchExploreSummary s;
  static_cast<void>(cli::run_bench_explore(o, log, &s));
  if (s.views != static_cast<std::size_t>(views)) return nullptr;
  return &cache.emplace(key, std::move(s)).first->second;
}

void BM_NbvPlan(benchmark::State& state) {
  const cli::BenchExploreSummary* m = model(state.range(0), state.range(1));
  if (m == nullptr) {
    state.SkipWithError("map not found (NBVSCOUT_DATA_DIR) or its exploration ended early");
    return;
  }
  std::vector<double> ms;
  std::uint64_t seed = 1;
  nbv::Plan last;
  std::size_t nodes = 0;
  for (auto _ : state) {
    nbv::PlannerParams p;
    p.candidates.seed = seed++;
    nbv::NbvPlanner planner(p);
    const auto t0 = std::chrono::steady_clock::now();
    last = planner.plan(m->region, m->position, m->visited);
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    state.SetIterationTime(s);
    ms.push_back(s * 1e3);
    nodes = planner.graph().node_count();
    benchmark::DoNotOptimize(last);
  }
  std::sort(ms.begin(), ms.end());
  double sum = 0.0;
  for (const double x : ms) sum += x;
  const std::size_t n = ms.size();
  state.counters["mean_ms"] = sum / static_cast<double>(n);
  state.counters["p95_ms"] = ms[std::min(n - 1, (n * 95 + 99) / 100 - 1)];
  state.counters["max_ms"] = ms.back();
  std::size_t edges = 0;
  for (const auto& ring : m->region.rings) edges += ring.size();
  state.counters["edges"] = static_cast<double>(edges);
  state.counters["nodes"] = static_cast<double>(nodes);
  state.counters["samples"] = static_cast<double>(last.samples);
  state.counters["kept"] = static_cast<double>(last.kept);
  state.counters["goal"] = last.status == nbv::PlanStatus::kGoal ? 1.0 : 0.0;
}

}  // namespace

// {map (0 office, 1 hospital_section), views}
BENCHMARK(BM_NbvPlan)->Args({0, 10})->Args({1, 10})->Args({1, 25})->Args({1, 45})->UseManualTime()->Unit(benchmark::kMillisecond)
    ->Iterations(40);

BENCHMARK_MAIN();
