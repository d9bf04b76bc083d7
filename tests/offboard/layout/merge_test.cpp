// Merging F' = F union f (labels, fusion), the robot-radius offset, the
// termination test, transient objects and the 360 deg merge of four views.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <random>

#include "offboard/layout/edge_fuser.hpp"
#include "offboard/layout/layout_builder.hpp"
#include "offboard/layout/millimetres.hpp"
#include "offboard/layout/region_merger.hpp"
#include "tests/support/scene.hpp"

namespace nbvscout::layout {
namespace {

constexpr EdgeLabel S = EdgeLabel::kSolid;
constexpr EdgeLabel F = EdgeLabel::kFree;

// Counter-clockwise rectangle; labels bottom, right, top, left.
LabelledRing rect(core::Vec2 lo, core::Vec2 hi, std::array<EdgeLabel, 4> labels) {
  LabelledRing r;
  r.path = {to_mm(lo), to_mm(core::Vec2{hi.x, lo.y}), to_mm(hi), to_mm(core::Vec2{lo.x, hi.y})};
  r.labels.assign(labels.begin(), labels.end());
  return r;
}

// Total length (m) of edges with `label` lying on the line y = y0 (or x = x0).
double length_on(const SafeRegion& region, EdgeLabel label, bool horizontal, double at) {
  double total = 0.0;
  for (const LabelledRing& r : region.rings) {
    for (std::size_t i = 0; i < r.size(); ++i) {
      const core::Vec2 a = to_m(r.path[i]);
      const core::Vec2 b = to_m(r.next(i));
      const bool on = horizontal ? std::abs(a.y - at) < 1e-3 && std::abs(b.y - at) < 1e-3
                                 : std::abs(a.x - at) < 1e-3 && std::abs(b.x - at) < 1e-3;
      if (on && r.labels[i] == label) total += norm(b - a);
    }
  }
  return total;
}

TEST(Merge, UnionKeepsEachEdgeLabelFromTheInputItLiesOn) {
  SafeRegion region;
  region.rings.push_back(rect({0.0, 0.0}, {2.0, 2.0}, {S, F, S, S}));
  RegionMerger merger(MergeParams{});
  (void)merger.merge(region, rect({1.0, 0.0}, {3.0, 2.0}, {F, S, F, F}));
  ASSERT_EQ(region.rings.size(), 1U);
  EXPECT_NEAR(region.area_m2(), 6.0, 1e-6);
  // Bottom: solid where the first square's solid edge runs (0..2), free beyond.
  EXPECT_NEAR(length_on(region, S, true, 0.0), 2.0, 1e-3);
  EXPECT_NEAR(length_on(region, F, true, 0.0), 1.0, 1e-3);
  EXPECT_NEAR(length_on(region, S, true, 2.0), 2.0, 1e-3);
  EXPECT_NEAR(length_on(region, S, false, 3.0), 2.0, 1e-3);  // the second square's right edge
  EXPECT_NEAR(length_on(region, S, false, 0.0), 2.0, 1e-3);
  // The first square's free right edge is inside the union now.
  EXPECT_NEAR(length_on(region, F, false, 2.0) + length_on(region, S, false, 2.0), 0.0, 1e-9);
}

TEST(Merge, EdgesSplitAtIntersectionsAreLabelled) {
  SafeRegion region;
  region.rings.push_back(rect({0.0, 0.0}, {2.0, 2.0}, {S, S, S, S}));
  RegionMerger merger(MergeParams{});
  // A free-edged square crossing the corner: output edges are pieces of inputs.
  const MergeStats st = merger.merge(region, rect({1.0, 1.0}, {3.0, 3.0}, {F, F, F, F}));
  EXPECT_GT(st.split_edges, 0U);
  EXPECT_EQ(st.unlabelled_edges, 0U);
  EXPECT_NEAR(region.area_m2(), 7.0, 1e-6);
  EXPECT_NEAR(length_on(region, S, true, 0.0), 2.0, 1e-3);
  EXPECT_NEAR(length_on(region, S, true, 2.0), 1.0, 1e-3);  // 0..1 of the first square's top survives
  EXPECT_NEAR(length_on(region, F, true, 3.0), 2.0, 1e-3);
  EXPECT_NEAR(length_on(region, S, false, 2.0), 1.0, 1e-3);  // 0..1 of its right edge
}

TEST(Merge, HolesStayHolesAndFillWhenSeen) {
  SafeRegion region;
  region.rings.push_back(rect({0.0, 0.0}, {4.0, 4.0}, {F, F, F, F}));
  LabelledRing hole = rect({1.0, 1.0}, {2.0, 2.0}, {S, S, S, S});
  std::reverse(hole.path.begin(), hole.path.end());  // clockwise: a hole
  region.rings.push_back(hole);
  EXPECT_NEAR(region.area_m2(), 15.0, 1e-6);
  EXPECT_FALSE(region.contains({1.5, 1.5}));
  EXPECT_TRUE(region.contains({3.0, 3.0}));
  RegionMerger merger(MergeParams{});
  (void)merger.merge(region, rect({3.0, 3.0}, {5.0, 5.0}, {F, F, F, F}));
  EXPECT_NEAR(region.area_m2(), 15.0 + 3.0, 1e-6);
  EXPECT_FALSE(region.contains({1.5, 1.5}));
  (void)merger.merge(region, rect({0.5, 0.5}, {2.5, 2.5}, {F, F, F, F}));
  EXPECT_TRUE(region.contains({1.5, 1.5}));
  EXPECT_NEAR(region.area_m2(), 19.0, 1e-6);
}

TEST(EdgeFusion, FusesNearlyCollinearEdgesOfOneLabelOnly) {
  LabelledRing r;
  // Bottom edge 0..4 m with 3 mm zig-zags (solid), then a 3 cm bump (solid), right, top, left.
  for (int i = 0; i <= 8; ++i) r.path.push_back(to_mm(core::Vec2{0.5 * i, (i % 2 == 1) ? 0.003 : 0.0}));
  r.path.push_back(to_mm(core::Vec2{4.5, 0.03}));
  r.path.push_back(to_mm(core::Vec2{5.0, 0.0}));
  r.path.push_back(to_mm(core::Vec2{5.0, 2.0}));
  r.path.push_back(to_mm(core::Vec2{2.5, 2.0}));  // top: free then solid, collinear
  r.path.push_back(to_mm(core::Vec2{0.0, 2.0}));
  r.labels.assign(r.path.size(), S);
  r.labels[r.path.size() - 3] = F;  // (5,2) -> (2.5,2) free
  EdgeFuser fuser(0.01, 0.03);
  const std::size_t removed = fuser.fuse(r);
  EXPECT_EQ(removed, 7U);  // the seven zig-zag vertices inside 0..4 m
  // What remains: (0,0) (4,0) (4.5,0.03) (5,0) (5,2) (2.5,2) (0,2).
  ASSERT_EQ(r.size(), 7U);
  std::size_t free_edges = 0;
  for (std::size_t i = 0; i < r.size(); ++i) {
    if (r.labels[i] == F) {
      ++free_edges;
      EXPECT_EQ(r.path[i], to_mm(core::Vec2{5.0, 2.0}));
      EXPECT_EQ(r.next(i), to_mm(core::Vec2{2.5, 2.0}));
    }
  }
  EXPECT_EQ(free_edges, 1U);
}

TEST(SafeRegion, ShrinkingByTheRobotRadius) {
  SafeRegion region;
  region.rings.push_back(rect({0.0, 0.0}, {4.0, 4.0}, {S, S, S, S}));
  double area = 0.0;
  for (const ClipperLib::Path& p : region.shrunk(0.5)) area += ClipperLib::Area(p);
  EXPECT_NEAR(area * 1e-6, 9.0, 1e-3);
  // A corridor narrower than the robot vanishes.
  SafeRegion narrow;
  narrow.rings.push_back(rect({0.0, 0.0}, {5.0, 0.4}, {S, S, S, S}));
  EXPECT_TRUE(narrow.shrunk(0.25).empty());
}

TEST(SafeRegion, TerminationTestCountsLongFreeEdges) {
  SafeRegion closed;
  closed.rings.push_back(rect({0.0, 0.0}, {4.0, 3.0}, {S, S, S, S}));
  EXPECT_TRUE(closed.termination(0.0).complete);
  SafeRegion open;
  open.rings.push_back(rect({0.0, 0.0}, {4.0, 3.0}, {S, F, S, S}));  // a 3 m free edge
  const TerminationReport t = open.termination(0.5);
  EXPECT_FALSE(t.complete);
  EXPECT_EQ(t.free_edges, 1U);
  EXPECT_EQ(t.free_edges_over, 1U);
  EXPECT_NEAR(t.longest_free_edge_m, 3.0, 1e-3);
  EXPECT_NEAR(t.solid_length_m, 11.0, 1e-3);
  EXPECT_TRUE(open.termination(3.5).complete);
  EXPECT_FALSE(SafeRegion{}.termination(1.0).complete);
}

TEST(Merge, TwoViewsOfARoomGiveItsWalls) {
  test::Scene s;
  s.box({-3.0, -2.0}, {5.0, 3.0});
  LayoutParams params;
  LayoutBuilder builder(params);
  (void)builder.add_at(test::local_model(s, core::Pose2{0.0, 0.0, 0.0}, params), core::Pose2{0.0, 0.0, 0.0}, false);
  (void)builder.add_at(test::local_model(s, core::Pose2{1.0, 0.0, std::numbers::pi}, params),
                       core::Pose2{1.0, 0.0, std::numbers::pi}, false);
  const SafeRegion& f = builder.model().region;
  ASSERT_EQ(f.rings.size(), 1U);
  EXPECT_NEAR(f.area_m2(), 8.0 * 5.0, 0.5);
  // Every solid edge lies on a wall of the room.
  std::vector<ModelSegment> walls;
  f.solid_segments(0.0, walls);
  ASSERT_FALSE(walls.empty());
  double length = 0.0;
  for (const ModelSegment& w : walls) {
    for (const core::Vec2 p : {w.a, w.b}) {
      const double d = std::min({std::abs(p.x + 3.0), std::abs(p.x - 5.0), std::abs(p.y + 2.0), std::abs(p.y - 3.0)});
      EXPECT_LT(d, 0.02) << p.x << ", " << p.y;
    }
    length += norm(w.b - w.a);
  }
  EXPECT_GT(length, 0.9 * 2.0 * (8.0 + 5.0));
  // Fusion leaves each wall in a few edges, not one per beam.
  EXPECT_LT(f.solid_edge_count(), 30U);
}

TEST(Transients, AnObjectSeenThroughLaterIsRecordedAndLeavesTheLayout) {
  test::Scene with_box;
  with_box.box({-3.0, -3.0}, {6.0, 3.0});
  with_box.box({2.5, -0.4}, {3.0, 0.4});  // a person-sized box
  test::Scene without = with_box;
  without.walls.resize(4);
  LayoutParams params;
  LayoutBuilder builder(params);
  const core::Pose2 a{0.0, 0.0, 0.0};
  const core::Pose2 b{0.3, 0.2, 0.0};
  (void)builder.add_at(test::local_model(with_box, a, params), a, false);
  // The box's face is solid in the layout.
  EXPECT_GT(length_on(builder.model().region, S, false, 2.5), 0.5);
  const StepReport r = builder.add_at(test::local_model(without, b, params), b, false);
  EXPECT_GE(r.transients_found, 1U);
  ASSERT_FALSE(builder.model().transients.empty());
  const TransientObject& t = builder.model().transients.front();
  EXPECT_EQ(t.step, 1U);
  for (const core::Vec2& p : t.polyline) {
    EXPECT_NEAR(p.x, 2.5, 0.03);
    EXPECT_LT(std::abs(p.y), 0.45);
  }
  EXPECT_NEAR(length_on(builder.model().region, S, false, 2.5), 0.0, 1e-9);
  EXPECT_TRUE(builder.model().region.contains({2.75, 0.0}));
}

TEST(Transients, WallsTouchedByTheNextViewAreNotTransient) {
  test::Scene s;
  s.box({-3.0, -2.0}, {5.0, 3.0});
  LayoutParams params;
  LayoutBuilder builder(params);
  std::mt19937 rng(3);
  test::ScanSpec spec;
  spec.noise_sigma_m = 0.01;
  for (int k = 0; k < 4; ++k) {
    const core::Pose2 p{0.5 * k, 0.1 * k, 0.3 * k};
    (void)builder.add_at(test::local_model(s, p, params, spec, &rng), p, k > 0);
  }
  EXPECT_TRUE(builder.model().transients.empty());
}

TEST(SmallObjects, SightingsOfOnePostAreOneObjectInTheWorldFrame) {
  test::Scene s;
  s.box({-4.0, -4.0}, {6.0, 4.0});
  s.box({2.0, 0.98}, {2.04, 1.02});  // a 4 cm post at (2.02, 1)
  LayoutParams params;
  LayoutBuilder builder(params);
  const core::Pose2 a{0.0, 0.0, 0.3};
  const core::Pose2 b{0.5, -0.5, 0.6};
  (void)builder.add_at(test::local_model(s, a, params), a, false);
  (void)builder.add_at(test::local_model(s, b, params), b, true);
  const auto& objects = builder.model().small_objects.objects();
  ASSERT_EQ(objects.size(), 1U);
  EXPECT_EQ(objects[0].sightings, 2U);
  EXPECT_NEAR(objects[0].centre.x, 2.02, 0.04);
  EXPECT_NEAR(objects[0].centre.y, 1.0, 0.04);
  // The post is no wall of the layout.
  std::vector<ModelSegment> walls;
  builder.model().region.solid_segments(0.0, walls);
  for (const ModelSegment& w : walls) EXPECT_GT(norm(0.5 * (w.a + w.b) - core::Vec2{2.02, 1.0}), 0.3);
}

}  // namespace
}  // namespace nbvscout::layout
