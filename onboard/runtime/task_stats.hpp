// TaskStats: what the loop measures of one task of the schedule
// (schedule.hpp), from CLOCK_MONOTONIC stamps taken at its release, start
// and end: runs, overruns (end later than release + budget), releases the
// timer skipped because the loop was late (periodic tasks), the worst run
// time, and histograms of the start latency (start - release) and the run
// time (end - start).
//
// Memory: two LatencyHistograms (28 KiB) inline. record() is O(1).
#pragma once

#include <cstdint>

#include "onboard/runtime/latency_histogram.hpp"

namespace nbvscout::runtime {

struct TaskStats {
  std::uint64_t runs = 0;
  std::uint64_t overruns = 0;
  std::uint64_t skipped_releases = 0;
  std::int64_t worst_run_ns = 0;
  std::int64_t worst_latency_ns = 0;
  LatencyHistogram latency;  // start - release
  LatencyHistogram run_time;  // end - start

  void record(std::int64_t release_ns, std::int64_t start_ns, std::int64_t end_ns, std::int64_t budget_ns) noexcept {
    ++runs;
    const std::int64_t late = start_ns - release_ns;
    const std::int64_t ran = end_ns - start_ns;
    latency.add(late);
    run_time.add(ran);
    if (late > worst_latency_ns) worst_latency_ns = late;
    if (ran > worst_run_ns) worst_run_ns = ran;
    if (end_ns - release_ns > budget_ns) ++overruns;
  }
};

}  // namespace nbvscout::runtime
