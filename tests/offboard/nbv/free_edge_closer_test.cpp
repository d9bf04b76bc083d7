// FreeEdgeCloser and RegionRaster on hand-made safe regions F (rings in mm,
// counter-clockwise: F on the left of every edge). The room is [0, 4]^2 with
// the robot at its centre (radius 0.25 m, clearance 0.1 m: its centre keeps
// within [0.35, 3.65]^2).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "offboard/layout/millimetres.hpp"
#include "offboard/layout/safe_region.hpp"
#include "offboard/nbv/free_edge_closer.hpp"
#include "offboard/nbv/free_space_graph.hpp"
#include "offboard/nbv/nbv_planner.hpp"
#include "offboard/nbv/region_raster.hpp"

namespace nbvscout::nbv {
namespace {

using core::Vec2;
using layout::EdgeLabel;
constexpr EdgeLabel S = EdgeLabel::kSolid;
constexpr EdgeLabel F = EdgeLabel::kFree;
constexpr double kDeg = std::numbers::pi / 180.0;

layout::SafeRegion region(const std::vector<Vec2>& pts, const std::vector<EdgeLabel>& labels) {
  layout::SafeRegion f;
  layout::LabelledRing r;
  for (const Vec2& p : pts) r.path.push_back(layout::to_mm(p));
  r.labels = labels;
  f.rings.push_back(r);
  return f;
}

// The room with a 1 m doorway (free) in its right wall.
layout::SafeRegion doorway() {
  return region({{0, 0}, {4, 0}, {4, 1.5}, {4, 2.5}, {4, 4}, {0, 4}}, {S, S, F, S, S, S});
}

// The room with a corridor 0.3 m wide (narrower than the robot) leaving its
// right wall at y in [1.85, 2.15] for 4 m; the corridor's walls are solid for
// their first metre and free beyond: seen only through the mouth, so at
// 73 deg or more from their normal.
layout::SafeRegion slit_corridor() {
  return region({{0, 0}, {4, 0}, {4, 1.85}, {5, 1.85}, {8, 1.85}, {8, 2.15}, {5, 2.15}, {4, 2.15}, {4, 4}, {0, 4}},
                {S, S, S, F, S, F, S, S, S, S});
}

PlannerSensing sensing(double big_r, double eta_deg) { return {0.0, big_r, eta_deg * kDeg}; }

constexpr PathParams kPath{0.25, 0.1, 0.02};
constexpr CloserParams kCloser{0.5, 0.125, 5.0 * kDeg, 0.05};

struct Decided {
  std::size_t open;
  std::vector<ClosedEdge> closed;
};

Decided decide(const layout::SafeRegion& f, const PlannerSensing& s) {
  FreeSpaceGraph graph(kPath);
  graph.build(f, {2.0, 2.0});
  FreeEdgeCloser closer(s, kCloser);
  closer.decide(f, graph);
  return {closer.open_count(), closer.closed_edges()};
}

// The room whose top wall is free from x = 0.5 to 3.5 (a wall seen only at
// grazing angles, say), and a fitted wall polyline `depth` behind it.
struct SliverCase {
  layout::SafeRegion f;
  std::vector<layout::ModelSegment> walls;
};

SliverCase sliver(double depth) {
  SliverCase c{region({{0, 0}, {4, 0}, {4, 4}, {3.5, 4}, {0.5, 4}, {0, 4}}, {S, S, S, F, S, S}), {}};
  // Fitted from inside the room: in increasing bearing, right to left.
  c.walls.push_back({{3.8, 4.0 + depth}, {2.2, 4.0 + depth}});
  c.walls.push_back({{2.2, 4.0 + depth}, {0.2, 4.0 + depth}});
  return c;
}

Decided decide_with_walls(const SliverCase& c, double wall_behind_m) {
  FreeSpaceGraph graph(kPath);
  graph.build(c.f, {2.0, 2.0});
  CloserParams p = kCloser;
  p.wall_behind_m = wall_behind_m;
  FreeEdgeCloser closer(sensing(8.0, 60.0), p);
  closer.decide(c.f, graph, c.walls);
  return {closer.open_count(), closer.closed_edges()};
}

TEST(FreeEdgeCloser, AFreeEdgeWithASeenWallJustBehindItIsClosed) {
  const Decided d = decide_with_walls(sliver(0.2), 0.35);
  EXPECT_EQ(d.open, 0U);
  ASSERT_EQ(d.closed.size(), 1U);
  EXPECT_EQ(d.closed[0].reason, ClosedReason::kWallBehind);
  EXPECT_NEAR(d.closed[0].a.x, 3.5, 1e-3);
  EXPECT_NEAR(d.closed[0].b.x, 0.5, 1e-3);
  EXPECT_STREQ(describe(d.closed[0].reason), "wall-behind");
}

TEST(FreeEdgeCloser, TheFarFaceOfAThinWallDoesNotCloseTheEdge) {
  // The same polyline fitted from beyond it (reversed: that sensor sat on the other side).
  SliverCase c = sliver(0.2);
  for (layout::ModelSegment& w : c.walls) std::swap(w.a, w.b);
  const Decided d = decide_with_walls(c, 0.35);
  EXPECT_EQ(d.open, 1U);
  EXPECT_TRUE(d.closed.empty());
}

TEST(FreeEdgeCloser, AWallDeeperThanTheBandLeavesTheEdgeOpen) {
  // 0.5 m behind: a strip the robot could need to know; it is seen head-on from the room.
  const Decided d = decide_with_walls(sliver(0.5), 0.35);
  EXPECT_EQ(d.open, 1U);
  EXPECT_TRUE(d.closed.empty());
}

TEST(FreeEdgeCloser, AWallBehindOnlyPartOfTheEdgeLeavesItOpen) {
  SliverCase c = sliver(0.2);
  c.walls.erase(c.walls.begin());  // nothing behind x in [2.2, 3.5]
  const Decided d = decide_with_walls(c, 0.35);
  EXPECT_EQ(d.open, 1U);
  EXPECT_TRUE(d.closed.empty());
}

TEST(FreeEdgeCloser, AWedgeAlongAWallStaysOpenWhereItLeavesTheWall) {
  // The free chain runs 0.2 m below the top wall's polyline from x = 3.5 to
  // 0.5, then back into the room to (2, 3): a wedge of unknown space whose
  // second edge has no wall behind it. The first edge alone would pass.
  SliverCase c{region({{0, 0}, {4, 0}, {4, 4}, {3.5, 4}, {0.5, 4}, {2, 3}, {0, 3}}, {S, S, S, F, F, S, S}), {}};
  c.walls.push_back({{3.8, 4.2}, {0.2, 4.2}});
  const Decided d = decide_with_walls(c, 0.35);
  EXPECT_EQ(d.open, 2U);
  EXPECT_TRUE(d.closed.empty());
}

TEST(FreeEdgeCloser, WithoutTheWallBehindTestTheSameEdgeStaysOpen) {
  const Decided d = decide_with_walls(sliver(0.2), 0.0);
  EXPECT_EQ(d.open, 1U);
  EXPECT_TRUE(d.closed.empty());
}

TEST(NbvPlanner, WallsAreTheMergedViewsPolylinesInFsFrame) {
  layout::LayoutModel model;
  layout::MergedView v;
  v.pose = {1.0, 2.0, 0.5 * std::numbers::pi};
  layout::LocalSegment wall;
  wall.a = {1.0, 0.0};
  wall.b = {2.0, 0.0};
  layout::LocalSegment object = wall;
  object.small_object = true;
  v.segments = {wall, object};
  model.views.push_back(v);
  std::vector<layout::ModelSegment> out;
  NbvPlanner::walls(model, out);
  ASSERT_EQ(out.size(), 1U);
  EXPECT_NEAR(out[0].a.x, 1.0, 1e-12);
  EXPECT_NEAR(out[0].a.y, 3.0, 1e-12);
  EXPECT_NEAR(out[0].b.x, 1.0, 1e-12);
  EXPECT_NEAR(out[0].b.y, 4.0, 1e-12);
}

TEST(FreeEdgeCloser, ADoorwaySeenHeadOnStaysOpen) {
  const Decided d = decide(doorway(), sensing(8.0, 60.0));
  EXPECT_EQ(d.open, 1U);
  EXPECT_TRUE(d.closed.empty());
}

TEST(FreeEdgeCloser, ACorridorNarrowerThanTheRobotIsClosedAsGrazing) {
  const Decided d = decide(slit_corridor(), sensing(8.0, 60.0));
  EXPECT_EQ(d.open, 0U);
  ASSERT_EQ(d.closed.size(), 2U);
  for (const ClosedEdge& c : d.closed) {
    EXPECT_EQ(c.reason, ClosedReason::kGrazing);
    // atan(0.3 / 1) = 16.7 deg above the walls at best, so 73.3 deg from their
    // normal; the sight lines are 5 deg apart: the best found is 75 deg.
    EXPECT_NEAR(c.best_incidence_rad, 75.0 * kDeg, 1e-9);
    EXPECT_NEAR(core::norm(c.b - c.a), 3.0, 1e-3);
  }
}

TEST(FreeEdgeCloser, AWiderEtaObservesTheSameCorridor) {
  const Decided d = decide(slit_corridor(), sensing(8.0, 80.0));
  EXPECT_EQ(d.open, 2U);
  EXPECT_TRUE(d.closed.empty());
}

TEST(FreeEdgeCloser, EdgesFartherThanRFromEveryReachablePlaceAreOutOfReach) {
  // The corridor's free walls start 1.35 m from the nearest reachable point (x = 3.65).
  const Decided d = decide(slit_corridor(), sensing(1.2, 60.0));
  EXPECT_EQ(d.open, 0U);
  ASSERT_EQ(d.closed.size(), 2U);
  for (const ClosedEdge& c : d.closed) {
    EXPECT_EQ(c.reason, ClosedReason::kOutOfReach);
    EXPECT_NEAR(c.best_incidence_rad, 0.5 * std::numbers::pi, 1e-12);
  }
}

TEST(FreeEdgeCloser, FromAStartThatReachesNothingNoEdgeIsOutOfReach) {
  // The out-of-reach case above, with the robot's estimate outside the
  // room's walls (an alignment error): no move into F crosses no solid edge,
  // so nothing is reachable. The edges stay open and the planner does not
  // call the run complete.
  const layout::SafeRegion f = slit_corridor();
  FreeSpaceGraph graph(kPath);
  graph.build(f, {2.0, 5.0});
  EXPECT_FALSE(graph.start_usable());
  FreeEdgeCloser closer(sensing(1.2, 60.0), kCloser);
  closer.decide(f, graph);
  EXPECT_EQ(closer.open_count(), 2U);
  EXPECT_TRUE(closer.closed_edges().empty());
  graph.build(f, {2.0, 2.0});
  EXPECT_TRUE(graph.start_usable());
  PlannerParams p;
  p.sensing = sensing(1.2, 60.0);
  p.path = kPath;
  NbvPlanner planner(p);
  EXPECT_EQ(planner.plan(f, {2.0, 2.0}).status, PlanStatus::kComplete);
  EXPECT_NE(planner.plan(f, {2.0, 5.0}).status, PlanStatus::kComplete);
}

TEST(FreeEdgeCloser, AnEdgeBeyondANarrowGapIsNotSeenFromTheOtherSide) {
  // Two rooms joined by a 0.3 m slit in a 0.2 m thick wall; the far room's
  // right wall is free. From the near room, sight lines through the slit
  // reach it (R 8 m), but nothing in the far room is reachable, and the
  // slit's own sides are solid, so the far wall is seen only through the
  // slit, head-on: it stays open. With the slit's sight line blocked by a
  // solid pillar in front of it (a hole in F), it is closed.
  const std::vector<Vec2> pts{{0, 0},   {4, 0},   {4, 1.85}, {4.2, 1.85}, {4.2, 0},  {8, 0},
                              {8, 4},   {4.2, 4}, {4.2, 2.15}, {4, 2.15}, {4, 4},    {0, 4}};
  const std::vector<EdgeLabel> labels{S, S, S, S, S, F, S, S, S, S, S, S};
  EXPECT_EQ(decide(region(pts, labels), sensing(8.0, 60.0)).open, 1U);
  layout::SafeRegion blocked = region(pts, labels);
  layout::LabelledRing pillar;  // clockwise: a hole
  for (const Vec2& p : std::vector<Vec2>{{5.0, 1.5}, {5.0, 2.5}, {5.2, 2.5}, {5.2, 1.5}}) {
    pillar.path.push_back(layout::to_mm(p));
  }
  pillar.labels = {S, S, S, S};
  blocked.rings.push_back(pillar);
  const Decided d = decide(blocked, sensing(8.0, 60.0));
  EXPECT_EQ(d.open, 0U);
  ASSERT_EQ(d.closed.size(), 1U);
  // Past the pillar, lines through the slit reach the far wall only at the slit's steepest angles.
  EXPECT_GT(d.closed[0].best_incidence_rad, 60.0 * kDeg);
}

TEST(FreeEdgeCloser, WhatAPlaceTheRobotSensedFromSeesIsNotOutOfReach) {
  // The two rooms of the test above, the slit blocked by the pillar: the
  // far room's free wall is closed. Had the robot sensed from the far room
  // (F lost the passage since: a misaligned view, views moved by the pose
  // graph), that room is reachable and its wall, head-on from there, stays
  // open: the planner does not call the run complete on it (no-candidate:
  // the robot cannot get there now). A place outside the goal region (too
  // near a wall) changes nothing.
  const std::vector<Vec2> pts{{0, 0},   {4, 0},   {4, 1.85}, {4.2, 1.85}, {4.2, 0},  {8, 0},
                              {8, 4},   {4.2, 4}, {4.2, 2.15}, {4, 2.15}, {4, 4},    {0, 4}};
  const std::vector<EdgeLabel> labels{S, S, S, S, S, F, S, S, S, S, S, S};
  layout::SafeRegion f = region(pts, labels);
  layout::LabelledRing pillar;
  for (const Vec2& p : std::vector<Vec2>{{5.0, 1.5}, {5.0, 2.5}, {5.2, 2.5}, {5.2, 1.5}}) pillar.path.push_back(layout::to_mm(p));
  pillar.labels = {S, S, S, S};
  f.rings.push_back(pillar);
  const auto open_with = [&](std::vector<Vec2> visited) {
    FreeSpaceGraph graph(kPath);
    graph.build(f, {2.0, 2.0});
    FreeEdgeCloser closer(sensing(8.0, 60.0), kCloser);
    closer.decide(f, graph, {}, visited);
    return closer.open_count();
  };
  EXPECT_EQ(open_with({}), 0U);
  EXPECT_EQ(open_with({{2.0, 2.0}}), 0U);
  EXPECT_EQ(open_with({{6.5, 3.0}}), 1U);
  EXPECT_EQ(open_with({{6.5, 3.9}}), 0U);
  PlannerParams p;
  p.sensing = sensing(8.0, 60.0);
  p.path = kPath;
  NbvPlanner planner(p);
  const std::vector<Vec2> near{{2.0, 2.0}};
  const std::vector<Vec2> far{{2.0, 2.0}, {6.5, 3.0}};
  EXPECT_EQ(planner.plan(f, {2.0, 2.0}, {}, {}, near).status, PlanStatus::kComplete);
  EXPECT_EQ(planner.plan(f, {2.0, 2.0}, {}, {}, far).status, PlanStatus::kNoCandidate);
}

TEST(NbvPlanner, EndsCompleteWhenEveryLongFreeEdgeIsClosedAndSaysWhy) {
  PlannerParams p;
  p.sensing = sensing(8.0, 60.0);
  NbvPlanner planner(p);
  const Plan plan = planner.plan(slit_corridor(), {2.0, 2.0});
  EXPECT_EQ(plan.status, PlanStatus::kComplete);
  ASSERT_EQ(plan.closed.size(), 2U);
  EXPECT_STREQ(describe(plan.closed[0].reason), "grazing");
  // The doorway is observable: the planner goes on, and closes nothing.
  NbvPlanner door(p);
  const Plan next = door.plan(doorway(), {2.0, 2.0});
  EXPECT_EQ(next.status, PlanStatus::kGoal);
  EXPECT_TRUE(next.closed.empty());
}

TEST(FreeEdgeCloser, AnIncompleteViewWithTheRobotAtItsApexStillSeesItsOwnEdges) {
  // Three of a view's four scans: F is a 270 deg sector of radius 3 m with
  // the robot at its apex (a vertex of F, outside the goal region); the
  // arc is solid, the two radii are free edges that the robot sees head-on
  // once it has moved off the apex.
  std::vector<Vec2> pts{{0.0, 0.0}};
  std::vector<EdgeLabel> labels{F};
  const int steps = 27;
  for (int k = 0; k <= steps; ++k) {
    const double a = 1.5 * std::numbers::pi * k / steps;
    pts.push_back({3.0 * std::cos(a), 3.0 * std::sin(a)});
    labels.push_back(k < steps ? S : F);
  }
  const layout::SafeRegion f = region(pts, labels);
  FreeSpaceGraph graph(kPath);
  graph.build(f, {0.0, 0.0});
  FreeEdgeCloser closer(sensing(8.0, 60.0), kCloser);
  closer.decide(f, graph);
  EXPECT_EQ(closer.open_count(), 2U);
  EXPECT_TRUE(closer.closed_edges().empty());
}

TEST(RegionRaster, LabelsEachComponent) {
  ClipperLib::Paths two{{{0, 0}, {1000, 0}, {1000, 1000}, {0, 1000}},
                        {{2000, 0}, {3000, 0}, {3000, 1000}, {2000, 1000}}};
  RegionRaster raster;
  raster.build(two, 0.05);
  EXPECT_EQ(raster.components(), 2U);
  const std::uint32_t left = raster.component({0.5, 0.5});
  const std::uint32_t right = raster.component({2.5, 0.5});
  EXPECT_NE(left, 0U);
  EXPECT_NE(right, 0U);
  EXPECT_NE(left, right);
  EXPECT_EQ(raster.component({0.03, 0.97}), left);
  EXPECT_EQ(raster.component({1.5, 0.5}), 0U);  // between them
  EXPECT_EQ(raster.component({-0.5, 0.5}), 0U);
  EXPECT_EQ(raster.cells_in(left), 400U);  // 20 x 20 cell centres inside the unit square
  EXPECT_EQ(raster.cells_in(right), 400U);
}

TEST(RegionRaster, AHoleIsOutside) {
  ClipperLib::Paths ring{{{0, 0}, {3000, 0}, {3000, 3000}, {0, 3000}}, {{1000, 1000}, {1000, 2000}, {2000, 2000}, {2000, 1000}}};
  RegionRaster raster;
  raster.build(ring, 0.1);
  EXPECT_EQ(raster.components(), 1U);
  EXPECT_EQ(raster.component({2.5, 2.5}), 1U);
  EXPECT_EQ(raster.component({1.5, 1.5}), 0U);
  EXPECT_EQ(raster.cells_in(1), 900U - 100U);
}

TEST(FreeEdgeCloser, ARobotStartingTooNearAWallStillReachesItsRoom) {
  // 0.1 m from the left wall: outside the goal region, which the graph moves it into.
  FreeSpaceGraph graph(kPath);
  const layout::SafeRegion f = doorway();
  graph.build(f, {0.1, 2.0});
  FreeEdgeCloser closer(sensing(8.0, 60.0), kCloser);
  closer.decide(f, graph);
  EXPECT_EQ(closer.open_count(), 1U);
  EXPECT_TRUE(closer.closed_edges().empty());
}

}  // namespace
}  // namespace nbvscout::nbv
