// onboard/runtime: the schedule table's invariants, percentiles from the
// latency histogram, release grids that skip what the loop missed, the
// bounded queue's drop count, pose interpolation.
#include <gtest/gtest.h>

#include <array>

#include "onboard/runtime/bounded_queue.hpp"
#include "onboard/runtime/latency_histogram.hpp"
#include "onboard/runtime/periodic_release.hpp"
#include "onboard/runtime/pose_history.hpp"
#include "onboard/runtime/schedule.hpp"
#include "onboard/runtime/task_stats.hpp"

namespace nbvscout::runtime {
namespace {

TEST(Schedule, ListsEveryTaskWithPeriodAndBudget) {
  EXPECT_EQ(kSchedule.size(), kTaskCount);
  EXPECT_EQ(spec(Task::kBaseControl).name, "base_control");
  EXPECT_EQ(spec(Task::kBaseControl).period_us, 20'000U);
  EXPECT_EQ(spec(Task::kFit).budget_us, 32'000U);
  EXPECT_EQ(spec(Task::kFit).trigger, Trigger::kEvent);
  EXPECT_TRUE(tick_fits(1'000));
  EXPECT_TRUE(tick_fits(5'000));
  EXPECT_FALSE(tick_fits(3'000));
  EXPECT_FALSE(tick_fits(0));
  EXPECT_FALSE(tick_fits(20'000));  // the 5 ms intake would miss releases
}

TEST(LatencyHistogram, QuantilesAreBinEdgesNeverAboveTheMaximum) {
  LatencyHistogram h;
  EXPECT_EQ(h.quantile_ns(0.999), 0);
  for (int i = 1; i <= 1000; ++i) h.add(i * 1000LL);  // 1..1000 us
  EXPECT_EQ(h.count(), 1000U);
  EXPECT_NEAR(static_cast<double>(h.quantile_ns(0.5)), 501e3, 1e3);
  EXPECT_NEAR(static_cast<double>(h.quantile_ns(0.999)), 1000e3, 1e3);
  EXPECT_EQ(h.quantile_ns(1.0), 1'000'000);
  h.add(5'000'000);  // 5 ms: a coarse bin
  EXPECT_EQ(h.max_ns(), 5'000'000);
  EXPECT_EQ(h.quantile_ns(1.0), 5'000'000);
  h.add(400'000'000);  // beyond the last bin: still the maximum
  EXPECT_EQ(h.quantile_ns(1.0), 400'000'000);
  EXPECT_EQ(h.quantile_ns(0.99), 993'000);  // the 992nd of 1002 samples is 992 us: its bin ends at 993
  h.add(-5);
  EXPECT_EQ(h.count(), 1003U);
  h.clear();
  EXPECT_EQ(h.count(), 0U);
}

TEST(TaskStats, AnOverrunIsARunEndingAfterReleasePlusBudget) {
  TaskStats s;
  s.record(0, 100, 900, 1'000);
  s.record(10'000, 10'500, 11'200, 1'000);  // late start + run: ends 1.2 us after release
  EXPECT_EQ(s.runs, 2U);
  EXPECT_EQ(s.overruns, 1U);
  EXPECT_EQ(s.worst_latency_ns, 500);
  EXPECT_EQ(s.worst_run_ns, 800);
}

TEST(PeriodicRelease, ServesOnceAndSkipsWhatWasMissed) {
  PeriodicRelease r;
  r.configure(1'000, 20);
  EXPECT_FALSE(r.due(999));
  std::uint64_t skipped = 9;
  ASSERT_TRUE(r.due(1'000));
  EXPECT_EQ(r.take(1'005, skipped), 1'000);
  EXPECT_EQ(skipped, 0U);
  EXPECT_EQ(r.next_ns(), 1'020);
  EXPECT_EQ(r.take(1'065, skipped), 1'020);  // 1040 and 1060 have passed as well
  EXPECT_EQ(skipped, 2U);
  EXPECT_EQ(r.next_ns(), 1'080);
  PeriodicRelease off;
  EXPECT_FALSE(off.due(1'000'000));
}

TEST(BoundedQueue, DropsAndCountsTheNewestWhenFull) {
  std::array<int, 3> storage{};
  BoundedQueue<int> q(storage);
  EXPECT_TRUE(q.empty());
  EXPECT_TRUE(q.push(1));
  EXPECT_TRUE(q.push(2));
  EXPECT_TRUE(q.push(3));
  EXPECT_FALSE(q.push(4));
  EXPECT_EQ(q.drops(), 1U);
  EXPECT_EQ(q.front(), 1);
  q.pop();
  EXPECT_TRUE(q.push(5));
  for (const int want : {2, 3, 5}) {
    ASSERT_FALSE(q.empty());
    EXPECT_EQ(q.front(), want);
    q.pop();
  }
  q.pop();
  EXPECT_TRUE(q.empty());
  EXPECT_EQ(q.pushes(), 4U);
}

TEST(PoseHistory, InterpolatesBetweenTheTwoPosesAroundTheTime) {
  PoseHistory h;
  EXPECT_NEAR(h.at(5).x, 0.0, 1e-12);
  h.add(1'000, {0.0, 0.0, 0.0});
  h.add(2'000, {1.0, -2.0, 0.5});
  h.add(2'000, {9.0, 9.0, 9.0});  // not later: ignored
  h.add(3'000, {1.0, -2.0, 1.5});
  EXPECT_NEAR(h.at(1'500).x, 0.5, 1e-12);
  EXPECT_NEAR(h.at(1'500).y, -1.0, 1e-12);
  EXPECT_NEAR(h.at(2'750).theta, 1.25, 1e-12);
  EXPECT_NEAR(h.at(500).theta, 0.0, 1e-12);
  EXPECT_NEAR(h.at(9'000).theta, 1.5, 1e-12);
  for (int i = 0; i < 100; ++i) h.add(10'000 + i * 10, {static_cast<double>(i), 0.0, 0.0});
  EXPECT_EQ(h.size(), PoseHistory::kCapacity);
  EXPECT_NEAR(h.at(0).x, 100.0 - PoseHistory::kCapacity, 1e-12);  // the oldest kept
  EXPECT_NEAR(h.at(10'985).x, 98.5, 1e-12);
}

}  // namespace
}  // namespace nbvscout::runtime
