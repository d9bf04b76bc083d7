// bench_fit: clustering + polyline fit of one real SICK scan per iteration,
// cycling through each CARMEN log, so the reported time is the time per scan.
// Each benchmark also reports the median, p99 and largest single timing, the
// worst scan (the largest over scans of each scan's fastest repetition; every
// scan is fitted at least three times) and the fit's figures.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "onboard/fit/scan_fitter.hpp"
#include "offboard/carmen/carmen_log.hpp"

namespace {

using nbvscout::fit::FitParams;
using nbvscout::fit::FitResult;
using nbvscout::core::Scan;
using nbvscout::fit::ScanFitter;

std::vector<nbvscout::core::Scan> load(const std::string& file) {
  std::vector<nbvscout::core::Scan> scans;
  std::string error;
  const auto log = nbvscout::carmen::read_log(std::filesystem::path(NBVSCOUT_DATA_DIR) / "carmen" / file, error);
  if (!log) return scans;
  scans.resize(log->scans.size());
  std::size_t n = 0;
  for (const auto& rec : log->scans) {
    if (nbvscout::carmen::to_scan(rec, nbvscout::carmen::BearingConvention::kStartAtMinus90,
                                  nbvscout::carmen::kDefaultMaxValidRange, scans[n])) {
      ++n;
    }
  }
  scans.resize(n);
  return scans;
}

void BM_FitScan(benchmark::State& state, const std::string& file) {
  const std::vector<nbvscout::core::Scan> scans = load(file);
  if (scans.empty()) {
    state.SkipWithError(("no CARMEN log " + file + " under " NBVSCOUT_DATA_DIR).c_str());
    return;
  }
  auto fitter = std::make_unique<ScanFitter>(FitParams{});
  auto result = std::make_unique<FitResult>();
  std::vector<double> micros;
  micros.reserve(static_cast<std::size_t>(state.max_iterations));
  // Each scan's own cost: the fastest of its repetitions, so that a
  // preemption by another process is not charged to the scan.
  std::vector<double> scan_best(scans.size(), 1e300);
  std::size_t i = 0;
  std::size_t vertices = 0;
  std::size_t discarded = 0;
  std::size_t valid = 0;
  for (auto _ : state) {
    const nbvscout::core::Scan& scan = scans[i];
    const auto t0 = std::chrono::steady_clock::now();
    fitter->fit(scan, *result);
    benchmark::DoNotOptimize(result->vertices.size());
    const auto t1 = std::chrono::steady_clock::now();
    const double us = std::chrono::duration<double, std::micro>(t1 - t0).count();
    state.SetIterationTime(us * 1e-6);
    micros.push_back(us);
    scan_best[i] = std::min(scan_best[i], us);
    vertices += result->vertices.size();
    discarded += result->discarded.size();
    valid += result->valid_beams;
    i = (i + 1) % scans.size();
  }
  std::sort(micros.begin(), micros.end());
  const auto at = [&](double q) { return micros[static_cast<std::size_t>(q * static_cast<double>(micros.size() - 1))]; };
  const double n = static_cast<double>(micros.size());
  state.counters["median_us"] = at(0.5);
  state.counters["p99_us"] = at(0.99);
  state.counters["max_us"] = micros.back();
  state.counters["worst_scan_us"] = *std::max_element(scan_best.begin(), scan_best.end());
  state.counters["beams"] = static_cast<double>(scans.front().count);
  state.counters["vertices_per_scan"] = static_cast<double>(vertices) / n;
  state.counters["discarded_pct"] = 100.0 * static_cast<double>(discarded) / static_cast<double>(valid);
}

struct LogFile {
  const char* name;
  const char* file;
  int scans;
};

const LogFile kLogs[] = {{"intel", "intel-corrected.log.gz", 910},
                         {"aces", "aces-corrected.log.gz", 440},
                         {"csail", "csail-corrected.log.gz", 406},
                         {"freiburg079", "freiburg-079-corrected.log.gz", 4791}};

const bool kRegistered = [] {
  for (const LogFile& log : kLogs) {
    benchmark::RegisterBenchmark((std::string("BM_FitScan/") + log.name).c_str(), BM_FitScan, std::string(log.file))
        ->UseManualTime()
        ->Iterations(std::max(3 * log.scans, 5000))
        ->Unit(benchmark::kMicrosecond);
  }
  return true;
}();

}  // namespace

BENCHMARK_MAIN();
