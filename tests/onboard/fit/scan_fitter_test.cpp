#include <gtest/gtest.h>

#include <algorithm>
#include <memory>
#include <numbers>

#include "onboard/fit/scan_fitter.hpp"
#include "tests/onboard/fit/fit_properties.hpp"
#include "tests/onboard/fit/synthetic_scan.hpp"

namespace nbvscout::fit {
namespace {

using testing::check_fit_contract;
using testing::make_scan;
using testing::Wall;

// A room 4 m ahead, 2 m to the right and 3 m to the left of the sensor.
const std::vector<Wall> kRoom{{4.0, -2.0, 4.0, 3.0}, {-1.0, -2.0, 4.0, -2.0}, {-1.0, 3.0, 4.0, 3.0}};

bool has_vertex_near(const FitResult& r, double x, double y, double tol) {
  return std::any_of(r.vertices.begin(), r.vertices.end(),
                     [&](const core::Point2f& v) { return std::hypot(v.x - x, v.y - y) <= tol; });
}

TEST(ScanFitter, RoomCornersBecomeVertices) {
  const core::Scan scan = make_scan(kRoom, 361);
  auto fitter = std::make_unique<ScanFitter>(FitParams{});
  auto result = std::make_unique<FitResult>();
  fitter->fit(scan, *result);
  check_fit_contract(scan, *result, 0.025);
  EXPECT_TRUE(has_vertex_near(*result, 4.0, -2.0, 0.05));
  EXPECT_TRUE(has_vertex_near(*result, 4.0, 3.0, 0.05));
  // Three walls: at most a handful of segments, not one per beam.
  EXPECT_LE(result->vertices.size(), 8U);
  EXPECT_TRUE(result->discarded.empty());
}

TEST(ScanFitter, NoisyWallStaysOneStraightSegment) {
  const std::vector<Wall> wall{{3.0, -10.0, 3.0, 10.0}};
  const core::Scan scan = make_scan(wall, 181, 0.005, 42);
  auto fitter = std::make_unique<ScanFitter>(FitParams{});
  auto result = std::make_unique<FitResult>();
  fitter->fit(scan, *result);
  check_fit_contract(scan, *result, 0.025);
  ASSERT_GE(result->polylines.size(), 1U);
  // The refit vertices lie on the true wall, within the noise.
  for (const core::Point2f& v : result->vertices) EXPECT_NEAR(v.x, 3.0, 0.012);
}

TEST(ScanFitter, OcclusionSplitsAndThinPoleIsDiscarded) {
  std::vector<Wall> scene = kRoom;
  scene.push_back({2.0, 0.5, 2.0, 1.0});        // a 50 cm panel in front of the far wall
  const double pole_y = -1.5 * std::tan(30.0 * std::numbers::pi / 180.0);
  scene.push_back({1.5, pole_y - 0.02, 1.5, pole_y + 0.02});  // a 4 cm pole on the -30 deg beam
  const core::Scan scan = make_scan(scene, 181);
  auto fitter = std::make_unique<ScanFitter>(FitParams{});
  auto result = std::make_unique<FitResult>();
  fitter->fit(scan, *result);
  check_fit_contract(scan, *result, 0.025);
  EXPECT_FALSE(result->discarded.empty());
  for (std::uint16_t beam : result->discarded) {
    const double b = scan.bearing(beam);
    EXPECT_NEAR(scan.range[beam] * std::cos(b), 1.5, 0.05) << "only the pole's beams are dropped";
  }
  // The panel is its own polyline with its ends near (2, 0.5) and (2, 1).
  bool panel = false;
  for (const Polyline& p : result->polylines) {
    const auto v = result->vertices_of(p);
    if (std::abs(v.front().x - 2.0) < 0.03 && std::abs(v.back().x - 2.0) < 0.03) panel = true;
  }
  EXPECT_TRUE(panel);
}

TEST(ScanFitter, OutOfRangeBeamsAreInvalidNotDiscarded) {
  const std::vector<Wall> short_wall{{3.0, -1.0, 3.0, 1.0}};  // most beams see nothing
  const core::Scan scan = make_scan(short_wall, 181);
  auto fitter = std::make_unique<ScanFitter>(FitParams{});
  auto result = std::make_unique<FitResult>();
  fitter->fit(scan, *result);
  check_fit_contract(scan, *result, 0.025);
  EXPECT_LT(result->valid_beams, 50);
  EXPECT_EQ(result->polylines.size(), 1U);
  EXPECT_TRUE(result->discarded.empty());
}

TEST(ScanFitter, SmallCapacityInstanceWorks) {
  using SmallScan = core::BasicScan<32>;
  const SmallScan scan = make_scan<32>(kRoom, 31);
  BasicScanFitter<32> fitter{FitParams{}};
  BasicFitResult<32> result;
  fitter.fit(scan, result);
  check_fit_contract(scan, result, 0.025);
  EXPECT_GE(result.polylines.size(), 1U);
}

TEST(ScanFitter, EmptyAndAllInvalidScans) {
  auto fitter = std::make_unique<ScanFitter>(FitParams{});
  auto result = std::make_unique<FitResult>();
  core::Scan scan = make_scan({}, 181);
  fitter->fit(scan, *result);
  EXPECT_EQ(result->valid_beams, 0);
  EXPECT_TRUE(result->polylines.empty());
  scan.count = 0;
  fitter->fit(scan, *result);
  EXPECT_TRUE(result->polylines.empty());
}

TEST(ScanFitter, BoundHoldsForEveryEpsilonAndTighterMeansMoreVertices) {
  const core::Scan scan = make_scan(kRoom, 361, 0.01, 5);
  std::vector<std::size_t> vertices;
  for (double eps : {0.10, 0.05, 0.025, 0.01}) {
    FitParams p;
    p.epsilon_m = eps;
    auto fitter = std::make_unique<ScanFitter>(p);
    auto result = std::make_unique<FitResult>();
    fitter->fit(scan, *result);
    check_fit_contract(scan, *result, eps);
    vertices.push_back(result->vertices.size());
  }
  EXPECT_LT(vertices.front(), vertices.back());
}

TEST(FitParams, ValidationNamesTheBadParameter) {
  FitParams p;
  EXPECT_EQ(validate(p), ParamError::kOk);
  p.epsilon_m = 0.0;
  EXPECT_EQ(validate(p), ParamError::kEpsilon);
  EXPECT_NE(describe(validate(p)).find("epsilon"), std::string_view::npos);
  p = FitParams{};
  p.max_gap_beams = 99;
  EXPECT_EQ(validate(p), ParamError::kMaxGap);
}

}  // namespace
}  // namespace nbvscout::fit
