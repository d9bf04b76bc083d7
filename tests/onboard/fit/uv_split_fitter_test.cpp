#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>
#include <vector>

#include "onboard/fit/uv_split_fitter.hpp"
#include "onboard/fit/vertex_refiner.hpp"

namespace nbvscout::fit {
namespace {

constexpr double kEps = 0.025;

core::BeamPoint at(double x, double y, std::uint16_t beam) {
  return core::BeamPoint{x, y, std::hypot(x, y), std::atan2(y, x), beam};
}

// Points where rays at the given bearings hit the line through (ax, ay) and (bx, by).
std::vector<core::BeamPoint> on_line(double ax, double ay, double bx, double by, double from_deg, double to_deg,
                               double step_deg, std::uint16_t first_beam = 0) {
  std::vector<core::BeamPoint> pts;
  std::uint16_t beam = first_beam;
  for (double d = from_deg; d <= to_deg + 1e-9; d += step_deg) {
    const double t = d * std::numbers::pi / 180.0;
    const double dx = std::cos(t);
    const double dy = std::sin(t);
    const double ex = bx - ax;
    const double ey = by - ay;
    const double r = (ax * ey - ay * ex) / (dx * ey - dy * ex);
    pts.push_back(core::BeamPoint{r * dx, r * dy, r, t, beam++});
  }
  return pts;
}

std::vector<std::uint16_t> fit(const std::vector<core::BeamPoint>& pts) {
  std::vector<std::uint16_t> breaks(pts.size());
  std::vector<IndexRange> stack(pts.size());
  breaks.resize(fit_breakpoints(pts, kEps, breaks, stack));
  return breaks;
}

std::vector<core::Point2f> chord_vertices(const std::vector<core::BeamPoint>& pts, const std::vector<std::uint16_t>& b) {
  std::vector<core::Point2f> v;
  for (auto i : b) v.push_back(core::Point2f{static_cast<float>(pts[i].x), static_cast<float>(pts[i].y)});
  return v;
}

TEST(UvSplitFitter, StraightWallIsOneSegment) {
  const auto pts = on_line(2.0, -5.0, 2.0, 5.0, -40.0, 40.0, 1.0);  // wall x = 2 m ahead
  const auto breaks = fit(pts);
  ASSERT_EQ(breaks.size(), 2U);
  EXPECT_EQ(breaks.front(), 0);
  EXPECT_EQ(breaks.back(), pts.size() - 1);
}

TEST(UvSplitFitter, CornerGetsOneVertexAtTheCorner) {
  // Right wall y = -c, front wall x = 3, meeting at the corner (3, -c) that the
  // -34 deg beam hits exactly.
  const double c = 3.0 * std::tan(34.0 * std::numbers::pi / 180.0);
  auto pts = on_line(-10.0, -c, 3.0, -c, -80.0, -34.0, 1.0);
  const std::size_t corner = pts.size() - 1;
  const auto front = on_line(3.0, -c, 3.0, 5.0, -33.0, 30.0, 1.0, static_cast<std::uint16_t>(pts.size()));
  pts.insert(pts.end(), front.begin(), front.end());
  const auto breaks = fit(pts);
  ASSERT_EQ(breaks.size(), 3U);
  EXPECT_EQ(breaks[1], corner);
  EXPECT_NEAR(pts[breaks[1]].x, 3.0, 1e-9);
  EXPECT_NEAR(pts[breaks[1]].y, -c, 1e-9);
  EXPECT_TRUE(polyline_within_bound(pts, breaks, chord_vertices(pts, breaks), kEps));
}

TEST(UvSplitFitter, NoiseInsideEpsilonDoesNotAddVertices) {
  auto pts = on_line(2.0, -5.0, 2.0, 5.0, -40.0, 40.0, 0.5);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> noise(-0.008, 0.008);
  for (auto& p : pts) {
    const double r = p.r + noise(rng);
    p = core::BeamPoint{r * std::cos(p.bearing), r * std::sin(p.bearing), r, p.bearing, p.beam};
  }
  EXPECT_EQ(fit(pts).size(), 2U);
}

TEST(UvSplitFitter, BoundHoldsExactlyOnAZigzag) {
  std::vector<core::BeamPoint> pts;
  for (std::uint16_t i = 0; i < 60; ++i) {
    const double x = 3.0 + ((i / 5) % 2 == 0 ? 0.0 : 0.2);  // 20 cm teeth
    pts.push_back(at(x, -1.5 + 0.05 * i, i));
  }
  const auto breaks = fit(pts);
  EXPECT_GT(breaks.size(), 10U);
  EXPECT_TRUE(polyline_within_bound(pts, breaks, chord_vertices(pts, breaks), kEps));
}

TEST(UvSplitFitter, HandlesAClusterSpanningTheWholeFieldOfView) {
  // A U-shaped room around the sensor: its end points are at -90 and +90 deg,
  // so the chord between them passes through the sensor.
  auto pts = on_line(-1.0, -1.0, 5.0, -1.0, -90.0, -19.0, 1.0);
  auto front = on_line(3.0, -5.0, 3.0, 5.0, -18.0, 18.0, 1.0, static_cast<std::uint16_t>(pts.size()));
  pts.insert(pts.end(), front.begin(), front.end());
  auto left = on_line(5.0, 1.0, -1.0, 1.0, 19.0, 90.0, 1.0, static_cast<std::uint16_t>(pts.size()));
  pts.insert(pts.end(), left.begin(), left.end());
  const auto breaks = fit(pts);
  ASSERT_GE(breaks.size(), 4U);
  ASSERT_LE(breaks.size(), 6U);
  EXPECT_TRUE(polyline_within_bound(pts, breaks, chord_vertices(pts, breaks), kEps));
}

TEST(UvSplitFitter, ChordTestIsTheEpsilonDistance) {
  // Three points: the middle one 2.4 cm, then 2.6 cm off the chord.
  std::vector<core::BeamPoint> pts{at(2.0, -1.0, 0), at(2.024, 0.0, 1), at(2.0, 1.0, 2)};
  EXPECT_TRUE(chord_within_bound(pts, 0, 2, kEps));
  pts[1] = at(2.026, 0.0, 1);
  EXPECT_FALSE(chord_within_bound(pts, 0, 2, kEps));
}

TEST(UvSplitFitter, RefusesTooSmallWorkspace) {
  const auto pts = on_line(2.0, -5.0, 2.0, 5.0, -10.0, 10.0, 1.0);
  std::vector<std::uint16_t> breaks(pts.size() - 1);
  std::vector<IndexRange> stack(pts.size());
  EXPECT_EQ(fit_breakpoints(pts, kEps, breaks, stack), 0U);
  EXPECT_EQ(fit_breakpoints(std::span<const core::BeamPoint>(pts.data(), 1), kEps, breaks, stack), 0U);
}

}  // namespace
}  // namespace nbvscout::fit
