// Zero heap allocations per scan after initialisation: every operator new in
// this binary is counted, and fitting scans (synthetic, and every scan of a
// real log when present) must not move the counter.
#include <gtest/gtest.h>

#include <filesystem>
#include <memory>

#include "onboard/fit/scan_fitter.hpp"
#include "offboard/carmen/carmen_log.hpp"
#include "tests/support/heap_counter.hpp"
#include "tests/onboard/fit/synthetic_scan.hpp"

namespace nbvscout::fit {
namespace {

TEST(FitAllocations, CounterSeesAllocations) {
  const std::size_t before = test::heap_allocations();
  auto probe = std::make_unique<int>(7);
  EXPECT_GT(test::heap_allocations(), before);
  EXPECT_EQ(*probe, 7);
}

TEST(FitAllocations, SyntheticScansAllocateNothing) {
  const std::vector<testing::Wall> room{{4.0, -2.0, 4.0, 3.0}, {-1.0, -2.0, 4.0, -2.0}, {-1.0, 3.0, 4.0, 3.0},
                                        {2.0, 0.5, 2.0, 1.0}};
  std::vector<core::Scan> scans;
  for (unsigned seed = 1; seed <= 20; ++seed) scans.push_back(testing::make_scan(room, 361, 0.01, seed));
  auto fitter = std::make_unique<ScanFitter>(FitParams{});
  auto result = std::make_unique<FitResult>();
  std::size_t vertices = 0;
  const std::size_t before = test::heap_allocations();
  for (const core::Scan& s : scans) {
    fitter->fit(s, *result);
    vertices += result->vertices.size();
  }
  const std::size_t allocations = test::heap_allocations() - before;
  EXPECT_EQ(allocations, 0U);
  EXPECT_GT(vertices, 0U);
}

TEST(FitAllocations, RealLogAllocatesNothingPerScan) {
  const auto path = std::filesystem::path(NBVSCOUT_DATA_DIR) / "carmen" / "csail-corrected.log.gz";
  if (!std::filesystem::exists(path)) GTEST_SKIP() << "no " << path;
  std::string error;
  const auto log = carmen::read_log(path, error);
  ASSERT_TRUE(log) << error;
  std::vector<core::Scan> scans(log->scans.size());
  for (std::size_t i = 0; i < scans.size(); ++i) {
    ASSERT_TRUE(carmen::to_scan(log->scans[i], carmen::BearingConvention::kStartAtMinus90,
                                carmen::kDefaultMaxValidRange, scans[i]));
  }
  auto fitter = std::make_unique<ScanFitter>(FitParams{});
  auto result = std::make_unique<FitResult>();
  std::size_t polylines = 0;
  const std::size_t before = test::heap_allocations();
  for (const core::Scan& s : scans) {
    fitter->fit(s, *result);
    polylines += result->polylines.size();
  }
  const std::size_t allocations = test::heap_allocations() - before;
  std::printf("[ figures  ] %zu scans fitted, %zu polylines, %zu heap allocations\n", scans.size(), polylines,
              allocations);
  EXPECT_EQ(allocations, 0U);
  EXPECT_GT(polylines, scans.size());
}

}  // namespace
}  // namespace nbvscout::fit
