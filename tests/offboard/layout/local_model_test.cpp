// The safe region of hand-made scenes: incidence, range limits, occlusion,
// field of view and small objects.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <limits>
#include <span>
#include <memory>
#include <numbers>

#include "offboard/layout/safe_region.hpp"
#include "offboard/layout/world_ring.hpp"
#include "tests/support/scene.hpp"

namespace nbvscout::layout {
namespace {

using test::Scene;

SafeRegion as_region(const LocalModel& m) {
  SafeRegion r;
  LabelledRing ring = to_world_ring(m, core::Pose2{});
  if (ring.size() >= 3) r.rings.push_back(std::move(ring));
  return r;
}

struct Edge {
  core::Vec2 a;
  core::Vec2 b;
};

std::vector<Edge> edges(const LocalModel& m, EdgeLabel label) {
  std::vector<Edge> out;
  for (std::size_t i = 0; i < m.region.size(); ++i) {
    if (m.labels[i] == label) out.push_back({m.region[i], m.region[(i + 1) % m.region.size()]});
  }
  return out;
}

LayoutParams params_with(double eta_deg, double max_range = 8.0, double min_range = 0.0) {
  LayoutParams p;
  p.sensing.max_incidence_rad = eta_deg * kDegree;
  p.sensing.max_range_m = max_range;
  p.sensing.min_range_m = min_range;
  EXPECT_TRUE(validate(p).empty()) << validate(p);
  return p;
}

// A side wall along y = 1 seen from the origin, at incidence atan(x) at x.
Scene corridor_side() {
  Scene s;
  s.walls.push_back({{6.0, 1.0}, {0.2, 1.0}});
  s.walls.push_back({{6.0, -2.0}, {6.0, 1.0}});
  return s;
}

TEST(LocalModel, GrazingWallIsExcludedAtEta50) {
  const LocalModel m = test::local_model(corridor_side(), core::Pose2{}, params_with(50.0));
  ASSERT_FALSE(m.empty());
  // Solid edges on the side wall end where the incidence reaches 50 deg: x = tan(50 deg).
  double max_x = 0.0;
  for (const Edge& e : edges(m, EdgeLabel::kSolid)) {
    if (std::abs(e.a.y - 1.0) < 0.03 && std::abs(e.b.y - 1.0) < 0.03) max_x = std::max({max_x, e.a.x, e.b.x});
  }
  EXPECT_NEAR(max_x, std::tan(50.0 * kDegree), 0.03);
  // Just inside the grazing part of the wall is not safe, and no vertex of f reaches it.
  const SafeRegion f = as_region(m);
  EXPECT_FALSE(f.contains({3.0, 0.9}));
  EXPECT_FALSE(f.contains({5.0, 0.9}));
  EXPECT_TRUE(f.contains({0.8, 0.9}));
  EXPECT_TRUE(f.contains({3.0, 0.3}));
  for (const core::Vec2& v : m.region) {
    if (v.x > 2.0 && v.x < 5.9) {  // the spiral leaves the wall tangentially at x = tan(eta)
      EXPECT_LT(v.y, 0.95) << v.x;
    }
  }
}

TEST(LocalModel, GrazingWallIsIncludedAtEta85) {
  const LocalModel m = test::local_model(corridor_side(), core::Pose2{}, params_with(85.0));
  ASSERT_FALSE(m.empty());
  double solid_on_wall = 0.0;
  for (const Edge& e : edges(m, EdgeLabel::kSolid)) {
    if (std::abs(e.a.y - 1.0) < 0.03 && std::abs(e.b.y - 1.0) < 0.03) solid_on_wall += norm(e.b - e.a);
  }
  // 0.2 <= x <= 6 is all below 85 deg (atan 6 = 80.5 deg); the fitter may drop
  // the last, most grazing beams, spaced ~0.6 m apart there.
  EXPECT_GT(solid_on_wall, 4.5);
  const SafeRegion f = as_region(m);
  EXPECT_TRUE(f.contains({3.0, 0.9}));
  EXPECT_TRUE(f.contains({4.0, 0.95}));
}

TEST(LocalModel, MaximalRangeCutsWallsAndBoundsTheRegion) {
  Scene s;
  s.walls.push_back({{6.0, -8.0}, {6.0, 8.0}});
  const LocalModel m = test::local_model(s, core::Pose2{}, params_with(70.0, 8.0));
  ASSERT_FALSE(m.empty());
  for (const core::Vec2& v : m.region) EXPECT_LE(norm(v), 8.0 + 1e-6);
  const auto solid = edges(m, EdgeLabel::kSolid);
  ASSERT_FALSE(solid.empty());
  double max_y = 0.0;
  for (const Edge& e : solid) {
    EXPECT_NEAR(e.a.x, 6.0, 0.03);
    EXPECT_NEAR(e.b.x, 6.0, 0.03);
    max_y = std::max({max_y, std::abs(e.a.y), std::abs(e.b.y)});
  }
  EXPECT_NEAR(max_y, std::sqrt(64.0 - 36.0), 0.05);
  // Nothing solid beyond R: a wall at 9 m leaves the half disc of radius R, all free.
  Scene far;
  far.walls.push_back({{9.0, -20.0}, {9.0, 20.0}});
  const LocalModel open = test::local_model(far, core::Pose2{}, params_with(70.0, 8.0));
  EXPECT_TRUE(edges(open, EdgeLabel::kSolid).empty());
  EXPECT_NEAR(as_region(open).area_m2(), 0.5 * std::numbers::pi * 64.0, 0.01 * 0.5 * std::numbers::pi * 64.0);
  // If the beams that miss the wall (|bearing| > atan(20 / 9) = 65.8 deg)
  // say nothing (NaN instead of no object within range), f is still R out
  // to the last beam that met the wall (65 deg: seen beyond R), and from each
  // fov edge grows from the
  // clear radius c along the spiral c exp(tan(eta) (|beta - edge| - d)), d
  // the beam spacing (1 deg), up to R: area = integral of rho^2 / 2.
  test::ScanSpec silent;
  silent.beyond_range_reads_inf = false;
  const LocalModel mf = test::local_model(far, core::Pose2{}, params_with(70.0, 8.0), silent);
  EXPECT_TRUE(edges(mf, EdgeLabel::kSolid).empty());
  const LayoutParams p70 = params_with(70.0, 8.0);
  const double c = p70.local.clear_radius_m;
  const double k = std::tan(70.0 * kDegree);
  double area = 0.0;
  constexpr int kSteps = 20000;
  for (int i = 0; i < kSteps; ++i) {
    const double beta = -0.5 * std::numbers::pi + std::numbers::pi * (i + 0.5) / kSteps;
    const double from_edge = 0.5 * std::numbers::pi - std::abs(beta);
    const double spiral = std::min(8.0, c * std::exp(k * std::max(0.0, from_edge - kDegree)));
    const double rho = std::abs(beta) <= 65.0 * kDegree ? 8.0 : spiral;
    area += 0.5 * rho * rho * std::numbers::pi / kSteps;
  }
  EXPECT_NEAR(as_region(mf).area_m2(), area, 0.02 * area);
  EXPECT_LT(area, 0.5 * std::numbers::pi * 64.0);
}

// The robot 0.5 m in front of a 0.9 m door, facing it; the room beyond
// ends 12 m away, beyond R = 8 (valid readings, no solid piece). Every beam
// through the door passed its jambs, so f reaches R across the door's whole
// width: the jambs' spirals (0.67 m away; 2.3 m at the door's middle) do
// not cut across rays seen beyond them. If those beams say nothing (NaN),
// the jambs' spirals bound f there.
TEST(LocalModel, RaysSeenThroughADoorAreFreeBeyondTheJambsSpirals) {
  Scene s;
  s.walls.push_back({{-5.0, 0.5}, {-0.45, 0.5}});
  s.walls.push_back({{0.45, 0.5}, {5.0, 0.5}});
  s.walls.push_back({{-20.0, 12.0}, {20.0, 12.0}});
  const core::Pose2 facing_door{0.0, 0.0, 0.5 * std::numbers::pi};
  const auto reach = [](const LocalModel& m, double bearing) {
    double r = 0.0;  // f's farthest vertex within 1 deg of the bearing (sensor frame)
    for (const core::Vec2& v : m.region) {
      if (std::abs(std::atan2(v.y, v.x) - bearing) <= kDegree) r = std::max(r, norm(v));
    }
    return r;
  };
  const LocalModel m = test::local_model(s, facing_door, params_with(60.0, 8.0));
  ASSERT_FALSE(m.empty());
  const double jamb = std::atan2(0.45, 0.5);  // the door's half width, seen from the sensor
  for (const double b : {0.0, 0.5 * jamb, -0.5 * jamb, 0.8 * jamb}) EXPECT_NEAR(reach(m, b), 8.0, 0.01) << b;
  // No part of f lies behind the door's wall (beyond it, within its ends 5 m out).
  for (const core::Vec2& v : m.region) {
    if (v.x > 0.5 + 0.02 && std::abs(v.y) < 9.0 * v.x) {
      EXPECT_LE(std::abs(v.y), 0.45 * v.x / 0.5 + 0.02) << v.x << "," << v.y;
    }
  }
  // The far wall gone and the beams silent: the jambs' spirals bound f.
  Scene near;
  near.walls = {s.walls[0], s.walls[1]};
  test::ScanSpec silent;
  silent.beyond_range_reads_inf = false;
  const LocalModel blind = test::local_model(near, facing_door, params_with(60.0, 8.0), silent);
  ASSERT_FALSE(blind.empty());
  const double k = std::tan(60.0 * kDegree);
  const double d = kDegree;  // the scan's beam spacing
  EXPECT_NEAR(reach(blind, 0.0), std::hypot(0.45, 0.5) * std::exp(k * (jamb - d)), 0.1);
}

TEST(LocalModel, MinimalRangeExcludesTheNearDisc) {
  Scene s;
  s.walls.push_back({{0.3, -0.2}, {0.3, 0.2}});
  s.walls.push_back({{4.0, -8.0}, {4.0, 8.0}});
  const LocalModel m = test::local_model(s, core::Pose2{}, params_with(70.0, 8.0, 0.5));
  ASSERT_FALSE(m.empty());
  for (const Edge& e : edges(m, EdgeLabel::kSolid)) EXPECT_NEAR(e.a.x, 4.0, 0.03);
  const SafeRegion f = as_region(m);
  EXPECT_FALSE(f.contains({0.1, 0.0}));
  EXPECT_FALSE(f.contains({0.0, 0.3}));
  EXPECT_TRUE(f.contains({2.0, 2.0}));
  EXPECT_FALSE(f.contains({1.5, 0.0}));  // behind the object closer than r
}

TEST(LocalModel, OcclusionLeavesTheShadowOutAndAddsFreeRays) {
  Scene s;
  s.box({2.0, -0.5}, {2.3, 0.5});
  s.walls.push_back({{5.0, -4.0}, {5.0, 4.0}});
  const LocalModel m = test::local_model(s, core::Pose2{}, params_with(70.0));
  ASSERT_FALSE(m.empty());
  const SafeRegion f = as_region(m);
  EXPECT_FALSE(f.contains({3.5, 0.0}));
  EXPECT_FALSE(f.contains({4.5, 0.5}));
  EXPECT_TRUE(f.contains({3.5, 1.5}));
  EXPECT_TRUE(f.contains({1.5, 0.0}));
  // Two free edges run along the occlusion rays, from the box (~2.1 m) to the wall (~5.2 m).
  int radial = 0;
  for (const Edge& e : edges(m, EdgeLabel::kFree)) {
    const core::Vec2 d = e.b - e.a;
    const core::Vec2 mid = 0.5 * (e.a + e.b);
    const bool fov_ray = norm(e.a) < 1e-6 || norm(e.b) < 1e-6;
    const bool behind_box = std::abs(bearing(mid)) < 0.3;  // not the spirals from the fov edges, which saw nothing
    if (!fov_ray && behind_box && norm(d) > 2.5 && std::abs(cross(d, mid)) < 0.05 * norm(d) * norm(mid)) ++radial;
  }
  EXPECT_EQ(radial, 2);
  // The box's face is solid, the wall's visible parts are solid.
  double box = 0.0;
  double wall = 0.0;
  for (const Edge& e : edges(m, EdgeLabel::kSolid)) {
    if (std::abs(e.a.x - 2.0) < 0.03) box += norm(e.b - e.a);
    if (std::abs(e.a.x - 5.0) < 0.03) wall += norm(e.b - e.a);
  }
  EXPECT_NEAR(box, 1.0, 0.06);
  EXPECT_GT(wall, 5.0);
}

TEST(LocalModel, SmallObjectIsAnApexOutsideTheLayout) {
  Scene s;
  s.box({1.98, -0.02}, {2.02, 0.02});
  s.walls.push_back({{5.0, -4.0}, {5.0, 4.0}});
  const LocalModel m = test::local_model(s, core::Pose2{}, params_with(70.0));
  ASSERT_EQ(m.small_objects.size(), 1U);
  EXPECT_NEAR(m.small_objects[0].centre.x, 1.98, 0.03);
  EXPECT_NEAR(m.small_objects[0].centre.y, 0.0, 0.03);
  for (const Edge& e : edges(m, EdgeLabel::kSolid)) EXPECT_NEAR(e.a.x, 5.0, 0.03);
  // f keeps the spike: the ray through the post stops at the post.
  const SafeRegion f = as_region(m);
  EXPECT_TRUE(f.contains({1.5, 0.0}));
  EXPECT_FALSE(f.contains({3.5, 0.0}));
  EXPECT_TRUE(f.contains({3.5, 0.5}));
  // A wide object is not small.
  Scene wide;
  wide.box({1.98, -0.4}, {2.02, 0.4});
  wide.walls.push_back({{5.0, -4.0}, {5.0, 4.0}});
  EXPECT_TRUE(test::local_model(wide, core::Pose2{}, params_with(70.0)).small_objects.empty());
}

TEST(LocalModel, FieldOfViewLimitsTheRegion) {
  Scene s;
  s.box({-3.0, -3.0}, {3.0, 3.0});
  LayoutParams p = params_with(70.0);
  p.sensing.fov_rad = 100.0 * kDegree;
  const LocalModel m = test::local_model(s, core::Pose2{}, p);
  ASSERT_FALSE(m.empty());
  for (const core::Vec2& v : m.region) {
    if (norm(v) > 1e-9) {
      EXPECT_LE(std::abs(bearing(v)), 50.0 * kDegree + 1e-6);
    }
  }
}

// A wall that crosses the right fov edge ray 0.3 m out, 10 deg off that ray
// (incidence 80 deg there and more beyond), runs into the field of view
// seen by no beam: every beam that would meet it is dropped, as the LMS
// drops returns beyond eta = 50 deg. f must not reach it; the clear radius
// (0.2 m) is where f's bound starts at that edge.
TEST(LocalModel, WallEnteringUnseenAtTheFovEdgeStaysOutside) {
  Scene s;
  s.box({-3.0, -3.0}, {3.0, 3.0});
  const core::Vec2 entry{0.0, -0.3};
  const core::Vec2 along{std::sin(10.0 * kDegree), -std::cos(10.0 * kDegree)};
  s.walls.push_back({entry - 0.05 * along, entry + 2.6 * along});
  const LayoutParams p = params_with(50.0, 2.75);
  core::Scan scan = test::cast(s, core::Pose2{}, test::ScanSpec{361, 180.0 * kDegree, 8.0, 0.0});
  std::size_t dropped = 0;
  for (std::size_t i = 0; i < scan.count; ++i) {
    const core::Vec2 q = core::polar(static_cast<double>(scan.range[i]), scan.bearing(i));
    if (scan.valid(i) && std::abs(cross(q - entry, along)) < 1e-6) {
      scan.range[i] = std::nanf("");
      ++dropped;
    }
  }
  ASSERT_TRUE(!scan.valid(0)) << "the edge beam meets the wall";
  ASSERT_GT(dropped, 5U);
  auto fitter = std::make_unique<fit::ScanFitter>(fit::FitParams{});
  auto fitted = std::make_unique<fit::FitResult>();
  fitter->fit(scan, *fitted);
  LocalModel m;
  LocalModelBuilder(p.sensing, p.local).build(scan, *fitted, m);
  ASSERT_FALSE(m.empty());
  const SafeRegion f = as_region(m);
  for (double t = 0.0; t <= 2.6; t += 0.01) {
    const core::Vec2 w = entry + t * along;
    // 2 mm off the wall on the field of view's side.
    EXPECT_FALSE(f.contains(w + 0.002 * core::Vec2{-along.y, along.x})) << "wall at " << t << " m";
  }
  EXPECT_TRUE(f.contains({1.0, 0.0}));
  EXPECT_TRUE(f.contains({1.5, 0.5}));
}

// The four scans of a 360 deg view in a 6 m x 4 m room, built as one local
// model: one ring round the sensor (no vertex at it), all of the room's
// walls solid, its whole area safe; behind every scan is what the next saw.
TEST(LocalModel, FourScansOfAViewMakeOneRegionRoundTheSensor) {
  Scene s;
  s.box({-2.5, -1.5}, {3.5, 2.5});
  const LayoutParams p = params_with(70.0);
  std::array<core::Scan, 4> scans;
  std::array<std::unique_ptr<fit::FitResult>, 4> fits;
  std::array<const core::Scan*, 4> scan_ptrs{};
  std::array<const fit::FitResult*, 4> fit_ptrs{};
  std::array<core::Pose2, 4> poses{};
  auto fitter = std::make_unique<fit::ScanFitter>(fit::FitParams{});
  for (std::size_t k = 0; k < 4; ++k) {
    poses[k] = core::Pose2{0.0, 0.0, 0.3 + 0.5 * std::numbers::pi * static_cast<double>(k)};
    scans[k] = test::cast(s, poses[k]);
    fits[k] = std::make_unique<fit::FitResult>();
    fitter->fit(scans[k], *fits[k]);
    scan_ptrs[k] = &scans[k];
    fit_ptrs[k] = fits[k].get();
  }
  // The view frame is scan 0's.
  std::array<core::Pose2, 4> in_view{};
  for (std::size_t k = 0; k < 4; ++k) in_view[k] = poses[0].between(poses[k]);
  LocalModelBuilder builder(p.sensing, p.local);
  LocalModel m;
  ASSERT_TRUE(builder.build_view(scan_ptrs, fit_ptrs, in_view, m));
  ASSERT_FALSE(m.empty());
  for (const core::Vec2& v : m.region) EXPECT_GT(norm(v), 1.0);
  const SafeRegion f = as_region(m);
  const core::Pose2 to_view = poses[0].inverse();
  EXPECT_NEAR(f.area_m2(), 24.0, 0.3);
  for (const core::Vec2 q : {core::Vec2{-2.3, -1.3}, core::Vec2{3.3, 2.3}, core::Vec2{-2.3, 2.3}, core::Vec2{3.3, -1.3}, core::Vec2{0.0, -1.0}}) {
    EXPECT_TRUE(f.contains(to_view.apply(q))) << q.x << ", " << q.y;
  }
  EXPECT_FALSE(f.contains(to_view.apply({-2.7, 0.0})));
  double solid = 0.0;
  for (const Edge& e : edges(m, EdgeLabel::kSolid)) solid += norm(e.b - e.a);
  EXPECT_NEAR(solid, 20.0, 0.3);
  // Scans that leave a gap (three of them), or that were not taken at one
  // position, make no view.
  EXPECT_FALSE(builder.build_view(std::span(scan_ptrs).first(3), std::span(fit_ptrs).first(3),
                                  std::span(in_view).first(3), m));
  EXPECT_TRUE(m.empty());
  in_view[2].x = 0.05;
  EXPECT_FALSE(builder.build_view(scan_ptrs, fit_ptrs, in_view, m));
}

TEST(LocalModel, RegionIsCounterClockwiseWithOneLabelPerEdge) {
  Scene s;
  s.box({-3.0, -2.0}, {4.0, 2.5});
  const LocalModel m = test::local_model(s, core::Pose2{}, params_with(70.0));
  ASSERT_FALSE(m.empty());
  EXPECT_EQ(m.labels.size(), m.region.size());
  double area2 = 0.0;
  for (std::size_t i = 0; i < m.region.size(); ++i) area2 += cross(m.region[i], m.region[(i + 1) % m.region.size()]);
  EXPECT_GT(area2, 0.0);
}

TEST(LocalModel, TooFewValidBeamsGiveAnEmptyRegion) {
  const Scene nothing;
  test::ScanSpec silent;  // no beam says anything (not even "no object within range")
  silent.beyond_range_reads_inf = false;
  const LocalModel m = test::local_model(nothing, core::Pose2{}, params_with(70.0), silent);
  EXPECT_TRUE(m.empty());
  EXPECT_EQ(m.valid_beams, 0);
}

// Beams that returned beyond R (+inf, as the base rebuilds them from the
// link's polylines) are free up to R: with no valid beam at all, f is the
// half disc of radius R, the fov edges included (they saw a surface).
TEST(LocalModel, BeamsThatReturnedBeyondRMakeTheRegionFreeUpToR) {
  const LayoutParams p = params_with(60.0, 3.0);
  core::Scan scan;
  scan.count = 181;
  scan.angle_min = static_cast<float>(-0.5 * std::numbers::pi);
  scan.angle_increment = static_cast<float>(kDegree);
  for (std::size_t i = 0; i < scan.count; ++i) scan.range[i] = std::numeric_limits<float>::infinity();
  auto fit = std::make_unique<fit::FitResult>();
  LocalModel m;
  LocalModelBuilder builder(p.sensing, p.local);
  builder.build(scan, *fit, m);
  ASSERT_FALSE(m.empty());
  EXPECT_EQ(m.valid_beams, 0);
  EXPECT_TRUE(edges(m, EdgeLabel::kSolid).empty());
  for (const core::Vec2& v : m.region) EXPECT_LE(norm(v), 3.0 + 1e-6);
  EXPECT_NEAR(as_region(m).area_m2(), 0.5 * std::numbers::pi * 9.0, 0.01 * 0.5 * std::numbers::pi * 9.0);
  // The same beams without a return (NaN) say nothing: no region.
  for (std::size_t i = 0; i < scan.count; ++i) scan.range[i] = std::nanf("");
  builder.build(scan, *fit, m);
  EXPECT_TRUE(m.empty());
}

// The lowest and highest ends of the fitted segments on the wall x = 2 of
// `scan`, and whether each is a real end.
struct NearWallEnds {
  double lowest = 1e9;
  double highest = -1e9;
  bool lower_real = false;
  bool upper_real = false;
};

NearWallEnds near_wall_ends(const core::Scan& scan, const LayoutParams& p) {
  const LocalModel m = test::local_model(scan, p);
  EXPECT_FALSE(m.empty());
  NearWallEnds e;
  for (const LocalSegment& sg : m.segments) {
    if (std::abs(sg.a.x - 2.0) > 0.05 || std::abs(sg.b.x - 2.0) > 0.05) continue;
    if (sg.a.y < e.lowest) {
      e.lowest = sg.a.y;
      e.lower_real = sg.a_real_end;
    }
    if (sg.b.y > e.highest) {
      e.highest = sg.b.y;
      e.upper_real = sg.b_real_end;
    }
  }
  return e;
}

// A wall x = 2 for y in [-0.5, 2.1], a far wall x = 6 behind it, R = 3. Its
// upper end is at 2.9 m, within real_end_jump_m of R: the beam past it that
// returned beyond R may have met the same wall going on out of range, so
// that end is not real. Its lower end (2.06 m) is: the beam past it is
// farther by more than the jump. Taken as no return (NaN), the beams past
// both ends would make both real.
TEST(LocalModel, AWallEndNearRIsRealOnlyIfTheBeamBeyondRIsFartherByTheJump) {
  Scene s;
  s.walls.push_back({{2.0, -0.5}, {2.0, 2.1}});
  s.walls.push_back({{6.0, -20.0}, {6.0, 20.0}});
  const LayoutParams p = params_with(70.0, 3.0);
  core::Scan scan = test::cast(s, core::Pose2{}, test::ScanSpec{361, 180.0 * kDegree, 50.0, 0.0});
  for (std::size_t i = 0; i < scan.count; ++i) {
    if (scan.valid(i) && scan.range[i] >= 3.0F) scan.range[i] = std::numeric_limits<float>::infinity();
  }
  NearWallEnds e = near_wall_ends(scan, p);
  EXPECT_NEAR(e.lowest, -0.5, 0.05);
  EXPECT_NEAR(e.highest, 2.1, 0.05);
  EXPECT_TRUE(e.lower_real);
  EXPECT_FALSE(e.upper_real);
  for (std::size_t i = 0; i < scan.count; ++i) {
    if (scan.beyond(i)) scan.range[i] = std::nanf("");
  }
  e = near_wall_ends(scan, p);
  EXPECT_NEAR(e.lowest, -0.5, 0.05);
  EXPECT_NEAR(e.highest, 2.1, 0.05);
  EXPECT_TRUE(e.lower_real);
  EXPECT_TRUE(e.upper_real);
}

// A wall x = 2 for y in [-0.5, 3.5], a far wall x = 6 behind it, eta 50 deg,
// beams beyond eta returning nothing (as the LMS and the simulator do). The
// wall's last return is at the incidence limit (y = 2 tan 50 deg = 2.38 m),
// and the wall going on beyond it could not have been seen: that end says
// nothing of the surface and is not real. The lower end is real (the beam
// past it meets the far wall), and so is the upper end of the same wall cut
// at y = 2.2, inside the limit, where the beam past it meets the far wall.
TEST(LocalModel, AnEndAtTheIncidenceLimitIsNotRealButOneInsideItIs) {
  const LayoutParams p = params_with(50.0);
  const auto ends_of = [&](double top) {
    Scene s;
    s.walls.push_back({{2.0, -0.5}, {2.0, top}});
    s.walls.push_back({{6.0, -20.0}, {6.0, 20.0}});
    core::Scan scan = test::cast(s, core::Pose2{}, test::ScanSpec{361, 180.0 * kDegree, 50.0, 0.0});
    for (std::size_t i = 0; i < scan.count; ++i) {
      const double b = scan.bearing(i);
      const core::Vec2 hit{scan.range[i] * std::cos(b), scan.range[i] * std::sin(b)};
      if (scan.valid(i) && hit.x < 2.05 && std::abs(b) > p.sensing.max_incidence_rad) scan.range[i] = std::nanf("");
    }
    return near_wall_ends(scan, p);
  };
  NearWallEnds e = ends_of(3.5);
  EXPECT_NEAR(e.lowest, -0.5, 0.05);
  EXPECT_NEAR(e.highest, 2.0 * std::tan(p.sensing.max_incidence_rad), 0.05);
  EXPECT_TRUE(e.lower_real);
  EXPECT_FALSE(e.upper_real);
  e = ends_of(2.2);
  EXPECT_NEAR(e.lowest, -0.5, 0.05);
  EXPECT_NEAR(e.highest, 2.2, 0.05);
  EXPECT_TRUE(e.lower_real);
  EXPECT_TRUE(e.upper_real);
}

}  // namespace
}  // namespace nbvscout::layout
