// The fitter on every scan of the four real SICK logs: the epsilon contract,
// the share of beams discarded, and the vertex count against the exact
// minimum-vertex fit (dynamic programming) on sampled clusters.
#include <gtest/gtest.h>

#include <filesystem>
#include <memory>
#include <tuple>

#include "onboard/fit/scan_fitter.hpp"
#include "onboard/fit/segment_distance.hpp"
#include "offboard/carmen/carmen_log.hpp"
#include "tests/onboard/fit/fit_properties.hpp"

namespace nbvscout::fit {
namespace {

std::optional<carmen::Log> load(const std::string& name) {
  std::string error;
  const auto path = std::filesystem::path(NBVSCOUT_DATA_DIR) / "carmen" / name;
  if (!std::filesystem::exists(path)) return std::nullopt;
  return carmen::read_log(path, error);
}

// The fewest vertices of any polyline with vertices on data points that keeps
// every point within epsilon of its segment. O(m^3).
std::size_t optimal_vertices(const std::vector<core::BeamPoint>& p, double eps) {
  const std::size_t m = p.size();
  std::vector<std::size_t> best(m, SIZE_MAX);
  best[0] = 1;
  for (std::size_t j = 1; j < m; ++j) {
    for (std::size_t i = 0; i < j; ++i) {
      if (best[i] == SIZE_MAX || best[i] + 1 >= best[j]) continue;
      bool ok = true;
      for (std::size_t k = i + 1; k < j && ok; ++k) {
        ok = distance_to_segment(p[k].x, p[k].y, p[i].x, p[i].y, p[j].x, p[j].y) <= eps;
      }
      if (ok) best[j] = best[i] + 1;
    }
  }
  return best[m - 1];
}

using Param = std::tuple<std::string, carmen::BearingConvention>;

class FitOnCarmen : public ::testing::TestWithParam<Param> {};

TEST_P(FitOnCarmen, EveryBeamWithinEpsilonAndVerticesNearOptimal) {
  const auto& [name, convention] = GetParam();
  const auto log = load(name);
  if (!log) GTEST_SKIP() << "no CARMEN log " << name << " under " << NBVSCOUT_DATA_DIR;
  ASSERT_TRUE(log->errors.empty()) << log->errors.front().message;
  const FitParams params;
  auto fitter = std::make_unique<ScanFitter>(params);
  auto result = std::make_unique<FitResult>();
  auto scan = std::make_unique<core::Scan>();
  std::size_t valid = 0;
  std::size_t discarded = 0;
  std::size_t vertices = 0;
  double worst = 0.0;
  double ratio_sum = 0.0;
  std::size_t ours_total = 0;
  std::size_t optimum_total = 0;
  std::size_t sampled = 0;
  for (std::size_t s = 0; s < log->scans.size(); ++s) {
    ASSERT_TRUE(carmen::to_scan(log->scans[s], convention, carmen::kDefaultMaxValidRange, *scan));
    fitter->fit(*scan, *result);
    worst = std::max(worst, testing::check_fit_contract(*scan, *result, params.epsilon_m));
    if (HasFailure()) return;
    valid += result->valid_beams;
    discarded += result->discarded.size();
    vertices += result->vertices.size();
    if (s % 7 != 0) continue;
    for (const Polyline& p : result->polylines) {
      std::vector<core::BeamPoint> pts;
      for (const core::BeamPoint& b : fitter->points()) {
        if (b.beam >= p.first_beam && b.beam <= p.last_beam) pts.push_back(b);
      }
      if (pts.size() < 3 || pts.size() > 150) continue;
      const std::size_t optimum = optimal_vertices(pts, params.epsilon_m - 1e-6);
      ASSERT_LE(optimum, p.vertex_count) << "fewer vertices than the exact optimum: the optimum search is wrong";
      ratio_sum += static_cast<double>(p.vertex_count) / static_cast<double>(optimum);
      ours_total += p.vertex_count;
      optimum_total += optimum;
      ++sampled;
    }
  }
  const double n = static_cast<double>(log->scans.size());
  const double mean_ratio = ratio_sum / static_cast<double>(sampled);
  std::printf(
      "[ figures  ] %s (%s): %zu scans, %.1f vertices/scan, %.2f%% of valid beams discarded, worst beam "
      "%.4f m; %zu sampled clusters: vertices/optimum mean %.3f, total %.3f\n",
      name.c_str(), convention == carmen::BearingConvention::kCentred ? "centred" : "start",
      log->scans.size(), static_cast<double>(vertices) / n,
      100.0 * static_cast<double>(discarded) / static_cast<double>(valid), worst, sampled, mean_ratio,
      static_cast<double>(ours_total) / static_cast<double>(optimum_total));
  ASSERT_GT(sampled, 100U);
  EXPECT_LE(mean_ratio, 1.2);
  // Conservative, not wasteful: most of the building is kept.
  EXPECT_LT(static_cast<double>(discarded) / static_cast<double>(valid), 0.2);
}

INSTANTIATE_TEST_SUITE_P(
    RealLogs, FitOnCarmen,
    ::testing::Values(Param{"intel-corrected.log.gz", carmen::BearingConvention::kStartAtMinus90},
                      Param{"intel-corrected.log.gz", carmen::BearingConvention::kCentred},
                      Param{"aces-corrected.log.gz", carmen::BearingConvention::kStartAtMinus90},
                      Param{"aces-corrected.log.gz", carmen::BearingConvention::kCentred},
                      Param{"csail-corrected.log.gz", carmen::BearingConvention::kStartAtMinus90},
                      Param{"freiburg-079-corrected.log.gz", carmen::BearingConvention::kStartAtMinus90},
                      Param{"freiburg-079-corrected.log.gz", carmen::BearingConvention::kCentred}),
    [](const ::testing::TestParamInfo<Param>& p) {
      std::string log = std::get<0>(p.param).substr(0, std::get<0>(p.param).find('-'));
      if (log == "freiburg") log = "freiburg079";
      return log + (std::get<1>(p.param) == carmen::BearingConvention::kCentred ? "_centred" : "_start");
    });

}  // namespace
}  // namespace nbvscout::fit
