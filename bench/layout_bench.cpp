// Align + merge per step on a building-size layout model, the cost the
// layout adds to every sensing position. The model is a real log's (intel or
// aces, Radish, read in place from NBVSCOUT_DATA_DIR) after `first` scans, built
// by the same pipeline as `nbvscout layout`; each iteration takes a fresh
// copy of that state (not timed) and adds the next scan's local model:
// alignment with the layout, transient detection, union, labels, fusion.
// The counters give the model's size (edges of F, views) at that point.
// Then the pose graph's optimisation and re-merge (BM_OptimiseAndRemerge).
#include <benchmark/benchmark.h>

#include <cstdint>
#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "offboard/layout/layout_builder.hpp"
#include "offboard/layout/local_model_builder.hpp"
#include "onboard/fit/scan_fitter.hpp"
#include "offboard/carmen/carmen_log.hpp"

namespace {

using nbvscout::layout::LayoutBuilder;
using nbvscout::layout::LayoutParams;
using nbvscout::layout::LocalModel;
using nbvscout::core::Pose2;

struct Replay {
  std::vector<LocalModel> locals;
  std::vector<nbvscout::core::Pose2> odometry;
};

// Every scan of a log as a local model with its raw odometry pose (paired by
// timestamp, as intel and aces allow).
std::optional<Replay> load(const std::string& name) {
  {
    const std::filesystem::path path = std::filesystem::path(NBVSCOUT_DATA_DIR) / "carmen" / (name + "-corrected.log.gz");
    std::string error;
    const std::optional<nbvscout::carmen::Log> log = nbvscout::carmen::read_log(path, error);
    if (!log || log->scans.empty()) return std::nullopt;
    std::map<double, nbvscout::core::Pose2> odo;
    for (const auto& o : log->odometry) odo.emplace(o.timestamp, o.pose);
    const LayoutParams params;
    auto fitter = std::make_unique<nbvscout::fit::ScanFitter>(nbvscout::fit::FitParams{});
    auto fitted = std::make_unique<nbvscout::fit::FitResult>();
    auto scan = std::make_unique<nbvscout::core::Scan>();
    nbvscout::layout::LocalModelBuilder local(params.sensing, params.local);
    Replay r;
    for (const auto& rec : log->scans) {
      const auto it = odo.find(rec.timestamp);
      if (it == odo.end() ||
          !nbvscout::carmen::to_scan(rec, nbvscout::carmen::BearingConvention::kStartAtMinus90,
                                     nbvscout::carmen::kDefaultMaxValidRange, *scan)) {
        continue;
      }
      fitter->fit(*scan, *fitted);
      r.locals.emplace_back();
      local.build(*scan, *fitted, r.locals.back());
      r.odometry.push_back(nbvscout::core::Pose2{it->second.x, it->second.y, it->second.theta});
    }
    return r;
  }
}

const std::optional<Replay>& replay_of(std::int64_t log) {
  static const std::optional<Replay> intel = load("intel");
  static const std::optional<Replay> aces = load("aces");
  return log == 0 ? intel : aces;
}

// The log named by the benchmark's first argument, or a skip.
const Replay* replay_or_skip(benchmark::State& state) {
  const std::optional<Replay>& replay = replay_of(state.range(0));
  if (!replay) {
    state.SkipWithError("the log was not found under NBVSCOUT_DATA_DIR/carmen");
    return nullptr;
  }
  return &*replay;
}

void BM_AlignAndMerge(benchmark::State& state) {
  const Replay* replay = replay_or_skip(state);
  if (replay == nullptr) return;
  const auto first = static_cast<std::size_t>(state.range(1));
  const std::size_t steps = 20;  // the scans after `first`, in turn
  if (first + steps >= replay->locals.size()) {
    state.SkipWithError("the log is shorter than the requested prefix");
    return;
  }
  LayoutBuilder base{LayoutParams{}};
  for (std::size_t i = 0; i < first; ++i) (void)base.add(replay->locals[i], replay->odometry[i]);
  std::size_t k = 0;
  double align_s = 0.0;
  double merge_s = 0.0;
  std::size_t reliable = 0;
  for (auto _ : state) {
    state.PauseTiming();
    LayoutBuilder b = base;
    const std::size_t step = k % steps;
    for (std::size_t i = 0; i < step; ++i) (void)b.add(replay->locals[first + i], replay->odometry[first + i]);
    state.ResumeTiming();
    const nbvscout::layout::StepReport r = b.add(replay->locals[first + step], replay->odometry[first + step]);
    benchmark::DoNotOptimize(r.alignment.pose);
    align_s += r.align_s;
    merge_s += r.merge_s;
    reliable += r.alignment.reliable ? 1 : 0;
    ++k;
  }
  const auto n = static_cast<double>(k);
  state.counters["edges"] = static_cast<double>(base.model().region.edge_count());
  state.counters["solid_edges"] = static_cast<double>(base.model().region.solid_edge_count());
  state.counters["views"] = static_cast<double>(base.model().views.size());
  state.counters["align_ms"] = 1e3 * align_s / n;
  state.counters["merge_ms"] = 1e3 * merge_s / n;
  state.counters["reliable"] = static_cast<double>(reliable) / n;
}

// Arguments: log (0 intel, 1 aces), scans merged before the timed step. intel
// after 300, 600 and 880 of its 910 scans (about 1,700, 2,800 and 3,500 edges
// in F); aces after 400 of 440 (about 5,500 edges).
BENCHMARK(BM_AlignAndMerge)
    ->ArgNames({"log", "first"})
    ->Args({0, 300})
    ->Args({0, 600})
    ->Args({0, 880})
    ->Args({1, 400})
    ->Unit(benchmark::kMillisecond)
    ->Iterations(60);

// The pose graph's optimisation and re-merge (LayoutBuilder::optimise(true))
// on the views of the first `views` scans of a log, merged without any
// optimisation so that every loop closure found on the way is still open:
// the solve moves the views, the re-merge rebuilds F from all of them.
// Issue 17's budget is 200 ms for 100 views; the counters split it.
void BM_OptimiseAndRemerge(benchmark::State& state) {
  const Replay* replay = replay_or_skip(state);
  if (replay == nullptr) return;
  const auto views = static_cast<std::size_t>(state.range(1));
  if (views > replay->locals.size()) {
    state.SkipWithError("the log is shorter than the requested prefix");
    return;
  }
  LayoutBuilder base{LayoutParams{}};
  for (std::size_t i = 0; i < views; ++i) (void)base.add(replay->locals[i], replay->odometry[i]);
  double solve_s = 0.0;
  double remerge_s = 0.0;
  double shift_m = 0.0;
  std::size_t k = 0;
  for (auto _ : state) {
    state.PauseTiming();
    LayoutBuilder b = base;
    state.ResumeTiming();
    const nbvscout::layout::GraphReport g = b.optimise(true);
    benchmark::DoNotOptimize(g.max_shift_m);
    solve_s += g.solve.seconds;
    remerge_s += g.remerge_s;
    shift_m = g.max_shift_m;
    ++k;
  }
  const auto n = static_cast<double>(k);
  state.counters["nodes"] = static_cast<double>(base.graph().nodes());
  state.counters["edges"] = static_cast<double>(base.graph().edges().size());
  state.counters["loops"] = static_cast<double>(base.graph().loop_edges());
  state.counters["solve_ms"] = 1e3 * solve_s / n;
  state.counters["remerge_ms"] = 1e3 * remerge_s / n;
  state.counters["max_shift_m"] = shift_m;
}

// Arguments: log (0 intel, 1 aces), scans merged (= views of the graph).
BENCHMARK(BM_OptimiseAndRemerge)
    ->ArgNames({"log", "views"})
    ->Args({0, 100})
    ->Args({0, 400})
    ->Args({1, 100})
    ->Unit(benchmark::kMillisecond)
    ->Iterations(10);

}  // namespace

BENCHMARK_MAIN();
