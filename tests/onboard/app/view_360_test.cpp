// View360 as a pure sequence: settle, scan, rotate, four times; a missing
// scan or a refused rotation aborts; a new view replaces one under way.
#include <gtest/gtest.h>

#include <vector>

#include "onboard/app/view_360.hpp"

namespace nbvscout::app {
namespace {

constexpr std::int64_t kCycle = 20'000'000;  // 50 Hz

TEST(View360, FourStopsEachSettledScannedAndTurned) {
  View360 v;
  v.configure(0.1, 1.0);
  std::int64_t t = 0;
  v.start(t);
  int scans = 0;
  int turns = 0;
  std::vector<int> stops;
  bool finished = false;
  bool moving = false;
  int moving_cycles = 0;
  for (int i = 0; i < 2000 && !finished; ++i) {
    t += kCycle;
    if (moving && --moving_cycles == 0) moving = false;  // the base turns for 10 cycles
    const View360::Request r = v.on_cycle(t, !moving);
    if (r.take_scan) {
      ++scans;
      EXPECT_EQ(v.phase(), View360::Phase::kScanning);
      EXPECT_FALSE(moving);
      stops.push_back(v.scanning_stop());
      v.scan_sent();
    }
    if (r.rotate) {
      EXPECT_EQ(v.scanning_stop(), 0) << "the stop's scan is sent";
      ++turns;
      EXPECT_EQ(turns, scans) << "a turn follows each scan";
      moving = true;
      moving_cycles = 10;
    }
    finished = r.finished;
  }
  EXPECT_TRUE(finished);
  EXPECT_EQ(scans, 4);
  EXPECT_EQ(turns, 4);
  EXPECT_EQ(stops, (std::vector<int>{1, 2, 3, 4}));
  EXPECT_EQ(v.scanning_stop(), 0);
  EXPECT_FALSE(v.active());
  EXPECT_EQ(v.counters().completed, 1U);
  EXPECT_EQ(v.counters().scans, 4U);
}

TEST(View360, WaitsForRestBeforeEachScan) {
  View360 v;
  v.configure(0.1, 1.0);
  v.start(0);
  std::int64_t t = 0;
  for (int i = 0; i < 20; ++i) EXPECT_FALSE(v.on_cycle(t += kCycle, false).take_scan);
  int cycles = 0;
  while (!v.on_cycle(t += kCycle, true).take_scan) ++cycles;
  EXPECT_GE(cycles, 4);  // 0.1 s at rest first
  EXPECT_LE(cycles, 6);
}

TEST(View360, AbortsWithoutItsScanOrItsRotation) {
  View360 v;
  v.configure(0.0, 0.5);
  v.start(0);
  std::int64_t t = 0;
  ASSERT_TRUE(v.on_cycle(t += kCycle, true).take_scan);
  for (int i = 0; i < 40 && v.active(); ++i) (void)v.on_cycle(t += kCycle, true);
  EXPECT_FALSE(v.active());
  EXPECT_EQ(v.counters().aborted, 1U);

  v.start(t);
  ASSERT_TRUE(v.on_cycle(t += kCycle, true).take_scan);
  v.scan_sent();
  ASSERT_TRUE(v.on_cycle(t += kCycle, true).rotate);
  v.rotation_refused();
  EXPECT_FALSE(v.active());
  EXPECT_EQ(v.counters().aborted, 2U);

  v.start(t);
  v.start(t);  // replaces the one under way
  EXPECT_EQ(v.counters().aborted, 3U);
  EXPECT_EQ(v.counters().started, 4U);
  v.cancel();
  EXPECT_FALSE(v.active());
}

}  // namespace
}  // namespace nbvscout::app
