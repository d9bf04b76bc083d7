#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <vector>

#include "onboard/fit/breakpoint_clusterer.hpp"

namespace nbvscout::fit {
namespace {

constexpr double kStep = 0.0174532925199;  // 1 deg

std::vector<core::BeamPoint> polar(const std::vector<double>& ranges) {
  std::vector<core::BeamPoint> pts;
  for (std::size_t i = 0; i < ranges.size(); ++i) {
    if (!std::isfinite(ranges[i])) continue;
    const double b = static_cast<double>(i) * kStep;
    pts.push_back(core::BeamPoint{ranges[i] * std::cos(b), ranges[i] * std::sin(b), ranges[i], b,
                            static_cast<std::uint16_t>(i)});
  }
  return pts;
}

TEST(FindClusters, SplitsAtOcclusionJump) {
  // A surface at 2 m, then one at 3 m behind it.
  const auto pts = polar({2.0, 2.0, 2.0, 2.0, 3.0, 3.0, 3.0});
  std::array<Cluster, 8> out{};
  ASSERT_EQ(find_clusters(pts, kStep, FitParams{}, out), 2U);
  EXPECT_EQ(out[0].begin, 0);
  EXPECT_EQ(out[0].end, 4);
  EXPECT_EQ(out[1].begin, 4);
  EXPECT_EQ(out[1].end, 7);
}

TEST(FindClusters, KeepsSmoothSurfaceWithNoiseTogether) {
  const auto pts = polar({2.00, 2.01, 1.99, 2.02, 2.00, 1.98});
  std::array<Cluster, 8> out{};
  ASSERT_EQ(find_clusters(pts, kStep, FitParams{}, out), 1U);
  EXPECT_EQ(out[0].size(), 6U);
}

TEST(FindClusters, BridgesOneInvalidBeamButNotTwo) {
  const double nan = std::nan("");
  std::array<Cluster, 8> out{};
  const auto one_gap = polar({2.0, 2.0, nan, 2.0, 2.0});
  EXPECT_EQ(find_clusters(one_gap, kStep, FitParams{}, out), 1U);
  const auto two_gap = polar({2.0, 2.0, nan, nan, 2.0, 2.0});
  EXPECT_EQ(find_clusters(two_gap, kStep, FitParams{}, out), 2U);
}

TEST(FindClusters, ThresholdGrowsWithRange) {
  // A 20 cm step between neighbours: a jump at 1 m, but within the
  // breakpoint distance at 15 m (15 * sin 1 / sin 9 = 1.67 m).
  std::array<Cluster, 8> out{};
  EXPECT_EQ(find_clusters(polar({1.0, 1.0, 1.2, 1.2}), kStep, FitParams{}, out), 2U);
  EXPECT_EQ(find_clusters(polar({15.0, 15.0, 15.2, 15.2}), kStep, FitParams{}, out), 1U);
}

TEST(FindClusters, StopsAtOutputCapacity) {
  const auto pts = polar({1.0, 5.0, 1.0, 5.0, 1.0});
  std::array<Cluster, 2> out{};
  EXPECT_EQ(find_clusters(pts, kStep, FitParams{}, out), 2U);
  EXPECT_EQ(find_clusters({}, kStep, FitParams{}, out), 0U);
}

}  // namespace
}  // namespace nbvscout::fit
