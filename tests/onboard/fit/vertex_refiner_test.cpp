#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "onboard/fit/vertex_refiner.hpp"

namespace nbvscout::fit {
namespace {

constexpr double kEps = 0.025;

core::BeamPoint at(double x, double y, std::uint16_t beam) {
  return core::BeamPoint{x, y, std::hypot(x, y), std::atan2(y, x), beam};
}

TEST(VertexRefiner, NoisyCornerVertexLandsNearTheTrueCorner) {
  // Two walls meeting at (3, 0): x = 3 - 0.5*y for y < 0 and x = 3 + 0.5*y for y > 0 ... a V.
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> noise(-0.01, 0.01);
  std::vector<core::BeamPoint> pts;
  std::uint16_t beam = 0;
  for (double y = -1.0; y <= 1.0 + 1e-9; y += 0.05) {
    const double x = 3.0 + 0.5 * std::abs(y) + noise(rng);
    pts.push_back(at(x, y, beam++));
  }
  const std::vector<std::uint16_t> breaks{0, 20, static_cast<std::uint16_t>(pts.size() - 1)};
  std::vector<core::Point2f> out(3);
  ASSERT_TRUE(refine_vertices(pts, breaks, kEps, out));
  EXPECT_NEAR(out[1].x, 3.0, 0.01);
  EXPECT_NEAR(out[1].y, 0.0, 0.02);
  EXPECT_NEAR(out[0].x, 3.5, 0.015);
  EXPECT_NEAR(out[0].y, -1.0, 0.015);
  EXPECT_NEAR(out[2].x, 3.5, 0.015);
}

TEST(VertexRefiner, CollinearNeighboursKeepTheBreakpoint) {
  std::vector<core::BeamPoint> pts;
  for (std::uint16_t i = 0; i < 21; ++i) pts.push_back(at(2.0, -1.0 + 0.1 * i, i));
  const std::vector<std::uint16_t> breaks{0, 10, 20};
  std::vector<core::Point2f> out(3);
  ASSERT_TRUE(refine_vertices(pts, breaks, kEps, out));
  EXPECT_NEAR(out[1].x, 2.0, 1e-5);
  EXPECT_NEAR(out[1].y, 0.0, 1e-5);
}

TEST(VertexRefiner, ReportsWhenTheBoundWouldBreak) {
  // One segment asked to cover a 20 cm-deep V: no line meets the bound, and
  // the verdict must agree with an independent check of the output.
  std::vector<core::BeamPoint> pts;
  for (std::uint16_t i = 0; i < 21; ++i) {
    const double y = -1.0 + 0.1 * i;
    pts.push_back(at(3.0 + 0.2 * std::abs(y), y, i));
  }
  const std::vector<std::uint16_t> breaks{0, 20};
  std::vector<core::Point2f> out(2);
  EXPECT_FALSE(refine_vertices(pts, breaks, kEps, out));
  EXPECT_FALSE(polyline_within_bound(pts, breaks, out, kEps));
  const std::vector<std::uint16_t> good_breaks{0, 10, 20};
  std::vector<core::Point2f> good(3);
  EXPECT_TRUE(refine_vertices(pts, good_breaks, kEps, good));
  EXPECT_TRUE(polyline_within_bound(pts, good_breaks, good, kEps));
}

TEST(PolylineWithinBound, ChecksBreakpointsAgainstBothSegments) {
  std::vector<core::BeamPoint> pts{at(2.0, -1.0, 0), at(2.0, 0.0, 1), at(1.0, 1.0, 2)};
  const std::vector<std::uint16_t> breaks{0, 1, 2};
  const std::vector<core::Point2f> good{{2.0F, -1.0F}, {2.0F, 0.0F}, {1.0F, 1.0F}};
  EXPECT_TRUE(polyline_within_bound(pts, breaks, good, kEps));
  const std::vector<core::Point2f> moved{{2.0F, -1.0F}, {2.1F, 0.0F}, {1.0F, 1.0F}};
  EXPECT_FALSE(polyline_within_bound(pts, breaks, moved, kEps));
}

}  // namespace
}  // namespace nbvscout::fit
