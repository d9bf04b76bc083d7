// The planner's parts on hand-made safe regions F (labelled rings in mm).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "offboard/layout/millimetres.hpp"
#include "offboard/layout/safe_region.hpp"
#include "offboard/nbv/free_space_graph.hpp"
#include "offboard/nbv/frontier_planner.hpp"
#include "offboard/nbv/nbv_planner.hpp"
#include "offboard/nbv/view_estimator.hpp"

namespace nbvscout::nbv {
namespace {

using layout::EdgeLabel;
using core::Vec2;
constexpr EdgeLabel S = EdgeLabel::kSolid;
constexpr EdgeLabel F = EdgeLabel::kFree;

layout::LabelledRing ring(const std::vector<core::Vec2>& pts, const std::vector<EdgeLabel>& labels) {
  layout::LabelledRing r;
  for (const core::Vec2& p : pts) r.path.push_back(layout::to_mm(p));
  r.labels = labels;
  return r;
}

// The square [-h, h]^2, counter-clockwise from (h, -h): edges right, top, left, bottom.
layout::SafeRegion square(double h, EdgeLabel right, EdgeLabel top, EdgeLabel left, EdgeLabel bottom) {
  layout::SafeRegion f;
  f.rings.push_back(ring({{h, -h}, {h, h}, {-h, h}, {-h, -h}}, {right, top, left, bottom}));
  return f;
}

PlannerSensing sensing(double r, double big_r, double eta_deg) {
  return {r, big_r, eta_deg * std::numbers::pi / 180.0};
}

// The estimate at every point of a 0.1 m grid over [x0, x1] x [y0, y1].
template <typename Visit>
void estimate_grid(ViewEstimator& estimator, double x0, double x1, double y0, double y1, Visit visit) {
  for (double x = x0; x <= x1; x += 0.1) {
    for (double y = y0; y <= y1; y += 0.1) visit(estimator.evaluate({x, y}));
  }
}

TEST(ViewEstimator, NewSpaceOfFourRaysThroughFreeEdges) {
  // Rays at 0, 90, 180, 270 deg leave the 2 m square at 1 m; R = 3 m leaves 2 m outside each.
  ViewEstimator est(sensing(0.0, 3.0, 85.0), 4);
  est.build(square(1.0, F, F, F, F));
  const ViewEstimate v = est.evaluate({0.0, 0.0});
  EXPECT_NEAR(v.new_space_m, 8.0, 1e-9);
  // Each ray's quarter sector from 1 to 3 m: (pi / 2) / 2 * (3^2 - 1^2) = 2 pi.
  EXPECT_NEAR(v.new_area_m2, 4.0 * 2.0 * std::numbers::pi, 1e-9);
  EXPECT_NEAR(v.overlap_m, 0.0, 1e-12);
}

TEST(ViewEstimator, NewSpaceCutAtSolidEdgeAndAtMinRange) {
  // The right edge is solid: the 0 deg ray stops there. r = 1.5 m: each
  // other ray counts only [1.5, 3] m outside.
  ViewEstimator est(sensing(1.5, 3.0, 85.0), 4);
  est.build(square(1.0, S, F, F, F));
  EXPECT_NEAR(est.evaluate({0.0, 0.0}).new_space_m, 3.0 * 1.5, 1e-9);
  EXPECT_NEAR(est.evaluate({0.0, 0.0}).new_area_m2, 3.0 * std::numbers::pi / 4.0 * (9.0 - 2.25), 1e-9);
  // Off centre, (0.5, 0): rays leave at 0.5 (solid, cut), 1, 1.5, 1 m.
  ViewEstimator est0(sensing(0.0, 3.0, 85.0), 4);
  est0.build(square(1.0, S, F, F, F));
  EXPECT_NEAR(est0.evaluate({0.5, 0.0}).new_space_m, 2.0 + 1.5 + 2.0, 1e-9);
}

TEST(ViewEstimator, ShortFreeGapsBlockLikeWalls) {
  // The right wall of the 2 m square has a 0.2 m free slit at y in [-0.1, 0.1].
  layout::SafeRegion f;
  f.rings.push_back(ring({{1, -1}, {1, -0.1}, {1, 0.1}, {1, 1}, {-1, 1}, {-1, -1}}, {S, F, S, S, S, S}));
  ViewEstimator open(sensing(0.0, 3.0, 85.0), 4, 0.0);
  open.build(f);
  EXPECT_NEAR(open.evaluate({0.0, 0.0}).new_space_m, 2.0, 1e-9);  // the 0 deg ray leaves through it
  ViewEstimator closed(sensing(0.0, 3.0, 85.0), 4, 0.5);
  closed.build(f);
  const ViewEstimate v = closed.evaluate({0.0, 0.0});
  EXPECT_NEAR(v.new_space_m, 0.0, 1e-12);
  EXPECT_NEAR(v.overlap_m, 3.0 * std::numbers::pi / 2.0, 1e-9);  // the three walls; a closed gap is no wall
}

TEST(ViewEstimator, ShortFreeEdgesBlockEvenInALongerChain) {
  // A corner the views cut short: two free edges of 0.39 m each (0.78 m in
  // all) bulge out of the square's right wall at y in [0.4, 1]. Each is
  // shorter than the termination test's 0.5 m, so the run may end with them
  // open: the 0 deg ray from (0, 0.55), which leaves F through the first at
  // x = 1.125, counts nothing behind it.
  layout::SafeRegion f;
  f.rings.push_back(ring({{1, -1}, {1, 0.4}, {1.25, 0.7}, {1, 1}, {-1, 1}, {-1, -1}}, {S, F, F, S, S, S}));
  ViewEstimator open(sensing(0.0, 3.0, 85.0), 4, 0.0);
  open.build(f);
  EXPECT_NEAR(open.evaluate({0.0, 0.55}).new_space_m, 3.0 - 1.125, 1e-9);
  ViewEstimator closed(sensing(0.0, 3.0, 85.0), 4, 0.5);
  closed.build(f);
  EXPECT_NEAR(closed.evaluate({0.0, 0.55}).new_space_m, 0.0, 1e-12);
}

TEST(ViewEstimator, OverlapIsVisibleSolidLengthUnderEta) {
  // One solid wall x = 1 from y = -1 to 1, seen from the origin. With
  // 4 rays only the head-on one hits: d * dtheta = pi / 2.
  ViewEstimator coarse(sensing(0.0, 3.0, 85.0), 4);
  coarse.build(square(1.0, S, F, F, F));
  EXPECT_NEAR(coarse.evaluate({0.0, 0.0}).overlap_m, std::numbers::pi / 2.0, 1e-9);
  // With fine rays the whole 2 m wall is seen (its ends at 45 deg < eta) ...
  ViewEstimator fine(sensing(0.0, 3.0, 85.0), 3600);
  fine.build(square(1.0, S, F, F, F));
  EXPECT_NEAR(fine.evaluate({0.0, 0.0}).overlap_m, 2.0, 0.01);
  // ... but with eta = 30 deg only |y| <= tan 30 deg.
  ViewEstimator narrow(sensing(0.0, 3.0, 30.0), 3600);
  narrow.build(square(1.0, S, F, F, F));
  EXPECT_NEAR(narrow.evaluate({0.0, 0.0}).overlap_m, 2.0 * std::tan(std::numbers::pi / 6.0), 0.01);
  // And beyond R it is not seen at all.
  ViewEstimator short_range(sensing(0.0, 0.9, 85.0), 3600);
  short_range.build(square(1.0, S, F, F, F));
  EXPECT_NEAR(short_range.evaluate({0.0, 0.0}).overlap_m, 0.0, 1e-12);
}

TEST(ViewEstimator, AFittedWallBehindAFreeEdgeHidesWhatLiesBehindIt) {
  // The 2 m square, its right edge free and the others solid; R = 3 m. The
  // rays through the free edge (within 45 deg of +x) see the wedge beyond
  // x = 1: 3600 rays approximate its area within R.
  const layout::SafeRegion f = square(1.0, F, S, S, S);
  ViewEstimator open(sensing(0.0, 3.0, 85.0), 3600, 0.0, 8.0);
  open.build(f);
  const double wedge = open.evaluate({0.0, 0.0}).new_area_m2;
  EXPECT_NEAR(wedge, 0.5 * (std::numbers::pi / 2.0) * 9.0 - 1.0, 0.02);  // quarter disc of R less the triangle inside F
  // A wall fitted 0.2 m behind the free edge, seen too obliquely to be solid
  // in F: only the strip x in [1, 1.2] of the wedge is new, a trapezoid of
  // 0.2 * (2 + 2.4) / 2 m^2; its back face does the same.
  const std::vector<layout::ModelSegment> wall{{.a = {1.2, -2.0}, .b = {1.2, 2.0}}};
  open.build(f, {}, wall);
  EXPECT_NEAR(open.evaluate({0.0, 0.0}).new_area_m2, 0.44, 0.01);
  const std::vector<layout::ModelSegment> back{{.a = {1.2, 2.0}, .b = {1.2, -2.0}}};
  open.build(f, {}, back);
  EXPECT_NEAR(open.evaluate({0.0, 0.0}).new_area_m2, 0.44, 0.01);
  // Beyond R the wall changes nothing.
  const std::vector<layout::ModelSegment> far{{.a = {5.0, -6.0}, .b = {5.0, 6.0}}};
  open.build(f, {}, far);
  EXPECT_NEAR(open.evaluate({0.0, 0.0}).new_area_m2, wedge, 1e-9);
}

TEST(ViewEstimator, OverlapCountsTheViewsPolylinesUpToTheLasersRange) {
  // F is the 2 m square, all free (R = 1.5 m reaches no wall). A fitted
  // wall x = 5, y in [-1, 1], free space on its left (towards the origin),
  // lies beyond R but within the laser's 8 m: it counts, 2 m.
  const std::vector<layout::ModelSegment> wall{{.a = {5.0, -1.0}, .b = {5.0, 1.0}}};
  const layout::SafeRegion f = square(1.0, F, F, F, F);
  ViewEstimator est(sensing(0.0, 1.5, 85.0), 3600, 0.0, 8.0);
  est.build(f, {}, wall);
  EXPECT_NEAR(est.evaluate({0.0, 0.0}).overlap_m, 2.0, 0.01);
  // Without the polylines, F has no solid edge: nothing.
  est.build(f);
  EXPECT_NEAR(est.evaluate({0.0, 0.0}).overlap_m, 0.0, 1e-12);
  // Beyond the laser's range, or seen from behind, it does not count.
  ViewEstimator near(sensing(0.0, 1.5, 85.0), 3600, 0.0, 4.0);
  near.build(f, {}, wall);
  EXPECT_NEAR(near.evaluate({0.0, 0.0}).overlap_m, 0.0, 1e-12);
  const std::vector<layout::ModelSegment> back{{.a = {5.0, 1.0}, .b = {5.0, -1.0}}};
  est.build(f, {}, back);
  EXPECT_NEAR(est.evaluate({0.0, 0.0}).overlap_m, 0.0, 1e-12);
  // A nearer 0.4 m wall at 3 m hides 0.4 * 5 / 3 m of it.
  const std::vector<layout::ModelSegment> both{{.a = {5.0, -1.0}, .b = {5.0, 1.0}}, {.a = {3.0, -0.2}, .b = {3.0, 0.2}}};
  est.build(f, {}, both);
  EXPECT_NEAR(est.evaluate({0.0, 0.0}).overlap_m, 0.4 + (2.0 - 0.4 * 5.0 / 3.0), 0.02);
}

TEST(NbvPlanner, OverlapFilterRejectsSamplesThatSeeNoSolidEdge) {
  PlannerParams p;
  p.sensing = sensing(0.0, 8.0, 85.0);
  p.candidates.samples = 50;
  // All free: lots of new space everywhere, but nothing to align with.
  NbvPlanner planner(p);
  const Plan none = planner.plan(square(2.0, F, F, F, F), {0.0, 0.0});
  EXPECT_EQ(none.status, PlanStatus::kNoCandidate);
  EXPECT_EQ(none.samples, 50U);
  EXPECT_EQ(none.kept, 0U);
  // One solid wall: samples now pass.
  NbvPlanner planner2(p);
  const Plan some = planner2.plan(square(2.0, S, F, F, F), {0.0, 0.0});
  EXPECT_EQ(some.status, PlanStatus::kGoal);
  EXPECT_GT(some.kept, 0U);
}

TEST(NbvPlanner, GoesTowardsTheOpenEndAndIsDeterministic) {
  // Corridor [0, 8] x [0, 2], solid walls, open (free) at x = 8; robot at (1, 1).
  layout::SafeRegion f;
  f.rings.push_back(ring({{0, 0}, {8, 0}, {8, 2}, {0, 2}}, {S, F, S, S}));
  PlannerParams p;
  p.sensing = sensing(0.0, 5.0, 85.0);
  NbvPlanner a(p);
  NbvPlanner b(p);
  const Plan pa = a.plan(f, {1.0, 1.0});
  const Plan pb = b.plan(f, {1.0, 1.0});
  ASSERT_EQ(pa.status, PlanStatus::kGoal);
  EXPECT_GT(pa.goal.x, 4.0);  // within R of the open end
  EXPECT_EQ(pa.goal, pb.goal);
  ASSERT_GE(pa.path.size(), 2U);
  EXPECT_EQ(pa.path.front(), (core::Vec2{1.0, 1.0}));
  EXPECT_EQ(pa.path.back(), pa.goal);
  EXPECT_NEAR(pa.path_length_m, core::norm(pa.goal - core::Vec2{1.0, 1.0}), 1e-9);
  EXPECT_NEAR(pa.score, pa.gain_m2 * std::exp(-p.candidates.lambda_per_m * pa.path_length_m), 1e-9);
  // A place already sensed from (or a failed goal) is not chosen again.
  NbvPlanner c(p);
  const std::vector<core::Vec2> avoid{pa.goal};
  const Plan pc = c.plan(f, {1.0, 1.0}, avoid);
  ASSERT_EQ(pc.status, PlanStatus::kGoal);
  EXPECT_GE(core::norm(pc.goal - pa.goal), p.candidates.revisit_radius_m);
}

TEST(NbvPlanner, TheChosenViewCarriesItsRefinedEstimate) {
  // The corridor [0, 8] x [0, 2] open at x = 8, the robot at (1, 1). The
  // goal's gain is the 720-ray estimate at the goal, not its 72-ray one,
  // and its score that gain discounted by the path.
  layout::SafeRegion f;
  f.rings.push_back(ring({{0, 0}, {8, 0}, {8, 2}, {0, 2}}, {S, F, S, S}));
  PlannerParams p;
  p.sensing = sensing(0.0, 5.0, 85.0);
  ASSERT_EQ(p.candidates.rays, 72U);
  ASSERT_EQ(p.candidates.refine_rays, 720U);
  NbvPlanner planner(p);
  const Plan plan = planner.plan(f, {1.0, 1.0});
  ASSERT_EQ(plan.status, PlanStatus::kGoal);
  ASSERT_TRUE(plan.closed.empty());
  ViewEstimator fine(p.sensing, 720, p.max_free_edge_m, p.candidates.overlap_range_m, p.candidates.wall_gap_m);
  fine.build(f);
  ViewEstimator coarse(p.sensing, 72, p.max_free_edge_m, p.candidates.overlap_range_m, p.candidates.wall_gap_m);
  coarse.build(f);
  EXPECT_NEAR(plan.gain_m2, fine.evaluate(plan.goal).new_area_m2, 1e-9);
  EXPECT_GT(std::abs(plan.gain_m2 - coarse.evaluate(plan.goal).new_area_m2), 1e-6);
  EXPECT_NEAR(plan.score, plan.gain_m2 * std::exp(-p.candidates.lambda_per_m * plan.path_length_m), 1e-9);
  // Without refinement the coarse estimate is the goal's.
  PlannerParams q = p;
  q.candidates.refine_rays = 0;
  NbvPlanner unrefined(q);
  const Plan plain = unrefined.plan(f, {1.0, 1.0});
  ASSERT_EQ(plain.status, PlanStatus::kGoal);
  EXPECT_NEAR(plain.gain_m2, coarse.evaluate(plain.goal).new_area_m2, 1e-9);
}

TEST(NbvPlanner, CompleteWhenNoViewAddsTheMinimumArea) {
  // The corridor open at x = 8: the best view sees a few m^2 through the
  // 2 m opening within R = 5. Asking for more than any view can add ends
  // the run, the opening closed as negligible-gain; asking for less plans it.
  layout::SafeRegion f;
  f.rings.push_back(ring({{0, 0}, {8, 0}, {8, 2}, {0, 2}}, {S, F, S, S}));
  PlannerParams p;
  p.sensing = sensing(0.0, 5.0, 85.0);
  const double reach = 0.5 * 5.0 * 5.0 * std::numbers::pi;  // no view sees more than half the disc of R beyond it
  p.candidates.min_gain_m2 = reach;
  NbvPlanner strict(p);
  const Plan done = strict.plan(f, {1.0, 1.0});
  EXPECT_EQ(done.status, PlanStatus::kComplete);
  ASSERT_EQ(done.closed.size(), 1U);
  EXPECT_EQ(done.closed[0].reason, ClosedReason::kNegligibleGain);
  EXPECT_NEAR(done.closed[0].a.x, 8.0, 1e-3);
  EXPECT_NEAR(core::norm(done.closed[0].b - done.closed[0].a), 2.0, 1e-3);
  p.candidates.min_gain_m2 = 1.0;
  NbvPlanner usual(p);
  const Plan go = usual.plan(f, {1.0, 1.0});
  ASSERT_EQ(go.status, PlanStatus::kGoal);
  EXPECT_GE(go.gain_m2, 1.0);
  EXPECT_LT(go.gain_m2, reach);
}

TEST(NbvPlanner, CompleteWhenNoViewSeesMoreThanTheMinimumNewSpace) {
  // A 4 m room whose top wall is free from x = 1 to 1.6, and 1 cm behind it
  // the solid wall of the room above (a sliver between two rooms' walls):
  // every ray through the edge meets that wall within a few centimetres, so
  // no view sees min_gain_m of new space although the edge is in plain view.
  // That is as negligible as too little area: complete, the edge closed as
  // negligible-gain, not no-candidate.
  layout::SafeRegion f;
  f.rings.push_back(ring({{0, 0}, {4, 0}, {4, 4}, {1.6, 4}, {1.0, 4}, {0, 4}}, {S, S, S, F, S, S}));
  f.rings.push_back(ring({{0, 4.01}, {4, 4.01}, {4, 8}, {0, 8}}, {S, S, S, S}));
  PlannerParams p;
  p.sensing = sensing(0.0, 5.0, 85.0);
  ViewEstimator estimator(p.sensing, p.candidates.rays, p.max_free_edge_m);
  estimator.build(f);
  double most = 0.0;
  estimate_grid(estimator, 0.4, 3.6, 0.4, 3.6, [&](const ViewEstimate& v) { most = std::max(most, v.new_space_m); });
  ASSERT_GT(most, 0.0);
  ASSERT_LT(most, p.candidates.min_gain_m);
  NbvPlanner planner(p);
  const Plan r = planner.plan(f, {2.0, 2.0});
  EXPECT_EQ(r.status, PlanStatus::kComplete);
  ASSERT_EQ(r.closed.size(), 1U);
  EXPECT_EQ(r.closed[0].reason, ClosedReason::kNegligibleGain);
  EXPECT_NEAR(core::norm(r.closed[0].b - r.closed[0].a), 0.6, 1e-3);
}

TEST(NbvPlanner, ViewsOnlyBehindAGapNarrowerThanTheRobotDoNotKeepARunOpen) {
  // Room A [0, 4]^2 and room B above it, [0, 4] x [4.3, 8.3], joined by a
  // 0.3 m neck: the robot (radius 0.25 m + 0.1 m clearance) cannot pass, so
  // the goal region is two rooms. B's top edge is free and in plain view
  // from A through the neck, but the views A affords add less than
  // min_gain_m2 and only views in B add more. Nobody stood in B: complete,
  // the edge closed as negligible-gain for the robot. Had the robot sensed
  // from B, the neck would be a passage F lost: no-candidate.
  layout::SafeRegion f;
  f.rings.push_back(ring({{0, 0}, {4, 0}, {4, 4}, {2.15, 4}, {2.15, 4.3}, {4, 4.3}, {4, 8.3}, {0, 8.3}, {0, 4.3},
                          {1.85, 4.3}, {1.85, 4}, {0, 4}},
                         {S, S, S, S, S, S, F, S, S, S, S, S}));
  PlannerParams p;
  p.sensing = sensing(0.0, 5.0, 85.0);
  ViewEstimator estimator(p.sensing, p.candidates.rays, p.max_free_edge_m);
  estimator.build(f);
  double in_a = 0.0;
  double in_b = 0.0;
  estimate_grid(estimator, 0.4, 3.6, 0.4, 3.6, [&](const ViewEstimate& v) { in_a = std::max(in_a, v.new_area_m2); });
  estimate_grid(estimator, 0.4, 3.6, 4.7, 7.9, [&](const ViewEstimate& v) { in_b = std::max(in_b, v.new_area_m2); });
  ASSERT_GT(in_b, in_a + 1.0);
  p.candidates.min_gain_m2 = std::max(p.candidates.min_gain_m2, 0.5 * (in_a + in_b));
  NbvPlanner planner(p);
  const Plan r = planner.plan(f, {2.0, 2.0});
  EXPECT_EQ(r.status, PlanStatus::kComplete);
  ASSERT_EQ(r.closed.size(), 1U);
  EXPECT_EQ(r.closed[0].reason, ClosedReason::kNegligibleGain);
  EXPECT_NEAR(r.closed[0].a.y, 8.3, 1e-3);
  const std::vector<core::Vec2> sensed_in_b{{2.0, 2.0}, {2.0, 6.0}};
  EXPECT_EQ(planner.plan(f, {2.0, 2.0}, {}, {}, sensed_in_b).status, PlanStatus::kNoCandidate);
}

TEST(NbvPlanner, AnAreaThatOnlyUnalignablePlacesSeeIsNoCandidateNotComplete) {
  // [-2, 2]^2 with only its left wall solid, R = 2: near the left wall a view
  // aligns but adds little; near the right corners it would add more but
  // sees no wall within R to align with. min_gain_m2 between the two.
  const layout::SafeRegion f = square(2.0, F, F, S, F);
  PlannerParams p;
  p.sensing = sensing(0.0, 2.0, 85.0);
  ViewEstimator estimator(p.sensing, p.candidates.rays, p.max_free_edge_m);
  estimator.build(f);
  double aligned = 0.0;
  double unaligned = 0.0;
  estimate_grid(estimator, -1.6, 1.6, -1.6, 1.6, [&](const ViewEstimate& v) {
    double& best = v.overlap_m > p.candidates.min_overlap_m ? aligned : unaligned;
    best = std::max(best, v.new_area_m2);
  });
  ASSERT_GT(unaligned, aligned + 0.5);
  p.candidates.min_gain_m2 = 0.5 * (aligned + unaligned);
  NbvPlanner planner(p);
  const Plan r = planner.plan(f, {-1.0, 0.0});
  EXPECT_EQ(r.status, PlanStatus::kNoCandidate);
  EXPECT_EQ(r.kept, 0U);
}

TEST(NbvPlanner, SamplesFindTheOneOpenWindowOfALargeRegion) {
  // A 60 m square hall, walled but for a 1 m window in its right wall at y in [0, 1];
  // robot at the left. With R = 5 m only ~1 % of the hall sees the window, so 20
  // uniform samples would mostly miss it; half the samples are drawn near free edges.
  layout::SafeRegion f;
  f.rings.push_back(ring({{30, -30}, {30, 0}, {30, 1}, {30, 30}, {-30, 30}, {-30, -30}}, {S, F, S, S, S, S}));
  PlannerParams p;
  p.sensing = sensing(0.0, 5.0, 85.0);
  p.candidates.samples = 20;
  NbvPlanner planner(p);
  const Plan plan = planner.plan(f, {-25.0, 0.0});
  ASSERT_EQ(plan.status, PlanStatus::kGoal);
  EXPECT_LT(core::norm(plan.goal - core::Vec2{30.0, 0.5}), 5.0);
  EXPECT_GT(plan.gain_m2, 0.0);
  EXPECT_GE(plan.kept, 5U);
}

TEST(FreeSpaceGraph, ShortestPathGoesAroundAnObstacle) {
  // A 10 m square with a 2 x 4 m obstacle (a clockwise hole) at the centre.
  layout::SafeRegion f;
  f.rings.push_back(ring({{-5, -5}, {5, -5}, {5, 5}, {-5, 5}}, {S, S, S, S}));
  f.rings.push_back(ring({{-1, -2}, {-1, 2}, {1, 2}, {1, -2}}, {S, S, S, S}));
  // radius 0.25 + clearance: the path hugs the hole's corners at radius + clearance.
  PathParams params;
  FreeSpaceGraph g(params);
  const core::Vec2 start{-3.0, 0.0};
  const core::Vec2 goal{3.0, 0.0};
  g.build(f, start);
  EXPECT_FALSE(g.visible(start, goal));
  const double c = params.robot_radius_m + params.clearance_m;
  const double expected = 2.0 * std::hypot(3.0 - 1.0 - c, 2.0 + c) + 2.0 * (1.0 + c);
  EXPECT_NEAR(g.distance_to(goal), expected, 0.005);
  const std::vector<core::Vec2> path = g.path_to(goal);
  ASSERT_EQ(path.size(), 4U);
  EXPECT_EQ(path.front(), start);
  EXPECT_EQ(path.back(), goal);
  for (std::size_t i = 0; i + 1 < path.size(); ++i) EXPECT_TRUE(g.visible(path[i], path[i + 1]));
  EXPECT_NEAR(std::abs(path[1].y), 2.0 + c, 0.005);
  // A point inside the obstacle is unreachable.
  EXPECT_FALSE(g.safe({0.0, 0.0}));
  EXPECT_EQ(g.distance_to({0.0, 0.0}), FreeSpaceGraph::kUnreachable);
}

TEST(FreeSpaceGraph, APlaceTheRobotStoodInKeepsAPinchedDoorwayAPassage) {
  // Rooms A [0, 4]^2 and B [0, 4] x [4.1, 8.1] behind a 0.1 m wall, joined
  // by a door F has 0.56 m wide: shrunk by the robot's 0.25 m and the
  // clearance, the goal region is two rings and the walls' region is shut
  // too. The robot stood in the doorway, at (2, 4.05).
  layout::SafeRegion f;
  f.rings.push_back(ring({{0, 0}, {4, 0}, {4, 4}, {2.28, 4}, {2.28, 4.1}, {4, 4.1}, {4, 8.1}, {0, 8.1}, {0, 4.1},
                          {1.72, 4.1}, {1.72, 4}, {0, 4}},
                         {S, S, S, S, S, S, S, S, S, S, S, S}));
  PathParams params;
  const core::Vec2 start{2.0, 2.0};
  const core::Vec2 goal{2.0, 6.0};
  FreeSpaceGraph plain(params);
  plain.build(f, start);
  EXPECT_EQ(plain.goal_region().size(), 2U);
  EXPECT_EQ(plain.distance_to(goal), FreeSpaceGraph::kUnreachable);
  // A place in the middle of A is within reach of one ring only: nothing changes.
  const std::vector<core::Vec2> in_a{{2.0, 2.0}, {1.0, 1.0}};
  FreeSpaceGraph mid(params);
  mid.build(f, start, {}, in_a);
  EXPECT_EQ(mid.node_count(), plain.node_count());
  EXPECT_EQ(mid.distance_to(goal), FreeSpaceGraph::kUnreachable);
  // The doorway: up to A's ring (y = 3.65), through the door, from B's (y = 4.45).
  const std::vector<core::Vec2> doorway{{2.0, 2.0}, {2.0, 4.05}};
  FreeSpaceGraph g(params);
  g.build(f, start, {}, doorway);
  const double c = params.robot_radius_m + params.clearance_m;
  EXPECT_NEAR(g.distance_to(goal), (4.0 - c - 2.0) + 0.4 + 0.4 + (6.0 - 4.1 - c), 0.02);
  const std::vector<core::Vec2> path = g.path_to(goal);
  ASSERT_EQ(path.size(), 5U);
  EXPECT_NEAR(path[1].y, 4.0 - c, 0.01);
  EXPECT_NEAR(path[2].x, 2.0, 1e-9);
  EXPECT_NEAR(path[2].y, 4.05, 1e-9);
  EXPECT_NEAR(path[3].y, 4.1 + c, 0.01);
  EXPECT_EQ(path.back(), goal);
  // With the door walled up, the place in it reaches A's ring only: B stays out of reach.
  layout::SafeRegion walled;
  walled.rings.push_back(ring({{0, 0}, {4, 0}, {4, 4}, {0, 4}}, {S, S, S, S}));
  walled.rings.push_back(ring({{0, 4.1}, {4, 4.1}, {4, 8.1}, {0, 8.1}}, {S, S, S, S}));
  FreeSpaceGraph shut(params);
  shut.build(walled, start, {}, std::vector<core::Vec2>{{2.0, 3.95}});
  EXPECT_EQ(shut.distance_to(goal), FreeSpaceGraph::kUnreachable);
}

// Whether segment [a, b] crosses or touches a solid edge of f.
bool crosses_solid(const layout::SafeRegion& f, core::Vec2 a, core::Vec2 b) {
  const auto orient = [](core::Vec2 p, core::Vec2 q, core::Vec2 r) { return core::cross(q - p, r - p); };
  for (const layout::LabelledRing& r : f.rings) {
    for (std::size_t i = 0; i < r.size(); ++i) {
      if (r.labels[i] != EdgeLabel::kSolid) continue;
      const core::Vec2 c = layout::to_m(r.path[i]);
      const core::Vec2 d = layout::to_m(r.next(i));
      if (orient(a, b, c) * orient(a, b, d) <= 0.0 && orient(c, d, a) * orient(c, d, b) <= 0.0) return true;
    }
  }
  return false;
}

TEST(FreeSpaceGraph, AFittedWallInsideFIsKeptOffLikeAnEdge) {
  // Two 4 m rooms side by side, x in [0, 4] and [4, 8], whose f overlapped
  // across the wall x = 4 between them (misaligned views): F is one 8 x 4 m
  // rectangle. The views fitted the wall's faces, x = 3.95 for y in [0, 3]
  // and x = 4.05 for y in [0, 3] (a 1 m door at the top, y in [3, 4]).
  layout::SafeRegion f;
  f.rings.push_back(ring({{0, 0}, {8, 0}, {8, 4}, {0, 4}}, {S, S, S, S}));
  const std::vector<layout::ModelSegment> walls{{.a = {3.95, 0.0}, .b = {3.95, 3.0}},
                                                {.a = {4.05, 3.0}, .b = {4.05, 0.0}}};
  PathParams params;
  const core::Vec2 start{2.0, 1.0};
  const core::Vec2 goal{6.0, 1.0};
  FreeSpaceGraph blind(params);
  blind.build(f, start);
  EXPECT_NEAR(blind.distance_to(goal), 4.0, 1e-6);  // straight through the wall
  FreeSpaceGraph g(params);
  g.build(f, start, walls);
  EXPECT_FALSE(g.visible(start, goal));
  EXPECT_FALSE(g.safe({4.0, 1.0}));
  // Through the door: up to y = 3 + the wall's band, across, and down.
  const double band = params.robot_radius_m + 0.5 * params.clearance_m;
  EXPECT_GT(g.distance_to(goal), 2.0 * (3.0 + band - 1.0));
  EXPECT_LT(g.distance_to(goal), 2.0 * std::hypot(2.0, 3.0 + band + params.clearance_m));
  const std::vector<core::Vec2> path = g.path_to(goal);
  ASSERT_GE(path.size(), 3U);
  for (const core::Vec2& p : path) EXPECT_TRUE(p.x < 3.95 - band + 1e-3 || p.x > 4.05 + band - 1e-3 || p.y > 3.0);
  // A polyline on F's boundary (the outer wall, fitted 1 cm inside) changes nothing.
  FreeSpaceGraph outer(params);
  const std::vector<layout::ModelSegment> boundary{{.a = {0.0, 0.01}, .b = {8.0, 0.01}}};
  outer.build(f, start, boundary);
  EXPECT_NEAR(outer.distance_to(goal), 4.0, 1e-6);
}

TEST(FreeSpaceGraph, AStartWithinTheClearanceOfAnObstacleReachesWhatLiesBehindIt) {
  // The square and obstacle above; the robot stands in the band above the obstacle's top edge,
  // in the walls' region (0.3 m) but not in the goal region (0.35 m), as a goal reached within
  // the arrival tolerance can leave it: inside it (0.32 m) and on its outer boundary (0.30 m, to
  // rounding). The goal region's corners at (+-1.35, 2.35), the nearest graph nodes, see the
  // first only along lines into the goal region's hole, not tangent to it (it reached nothing,
  // and an office run ended no-candidate); from the second, on a notched boundary of a real
  // layout, no line cleared the walls' region (simple_rooms). Each first moves up onto the
  // goal region, then around the obstacle.
  layout::SafeRegion f;
  f.rings.push_back(ring({{-5, -5}, {5, -5}, {5, 5}, {-5, 5}}, {S, S, S, S}));
  f.rings.push_back(ring({{-1, -2}, {-1, 2}, {1, 2}, {1, -2}}, {S, S, S, S}));
  const PathParams params;
  const double c = params.robot_radius_m + params.clearance_m;
  const core::Vec2 goal{0.0, -3.0};
  for (const double y : {2.32, 2.0 + params.robot_radius_m + 0.5 * params.clearance_m}) {
    SCOPED_TRACE(y);
    FreeSpaceGraph g(params);
    const core::Vec2 start{0.0, y};
    g.build(f, start);
    EXPECT_FALSE(g.goal_region_interior(start));
    ASSERT_TRUE(g.start_usable());
    const double expected = (2.0 + c - y) + (1.0 + c) + 2.0 * (2.0 + c) + std::hypot(1.0 + c, 3.0 - 2.0 - c);
    EXPECT_NEAR(g.distance_to(goal), expected, 0.01);
    const std::vector<core::Vec2> path = g.path_to(goal);
    ASSERT_EQ(path.size(), 5U);
    EXPECT_EQ(path.front(), start);
    EXPECT_NEAR(path[1].x, 0.0, 0.005);
    EXPECT_NEAR(path[1].y, 2.0 + c, 0.005);
    EXPECT_EQ(path.back(), goal);
    for (std::size_t i = 0; i + 1 < path.size(); ++i) EXPECT_FALSE(crosses_solid(f, path[i], path[i + 1]));
  }
}

TEST(FreeSpaceGraph, FirstMoveFromAStartTooNearAWallIsChecked) {
  // Room [0, 4]^2 and, 0.1 m beyond its top wall, a 0.4 m pocket [0, 4] x [4.1, 4.5]
  // (narrower than the robot: no goal region), both walled all round.
  layout::SafeRegion f;
  f.rings.push_back(ring({{0, 0}, {4, 0}, {4, 4}, {0, 4}}, {S, S, S, S}));
  f.rings.push_back(ring({{0, 4.1}, {4, 4.1}, {4, 4.5}, {0, 4.5}}, {S, S, S, S}));
  const PathParams params;
  const core::Vec2 goal{2.0, 2.0};
  // In the room 0.2 m from its top wall (closer than radius + clearance / 2): the path first
  // moves straight down to the goal region, 0.35 m from the wall, and every move clears the walls.
  FreeSpaceGraph near_wall(params);
  const core::Vec2 start{2.0, 3.8};
  near_wall.build(f, start);
  EXPECT_FALSE(near_wall.safe(start));
  const std::vector<core::Vec2> path = near_wall.path_to(goal);
  ASSERT_EQ(path.size(), 3U);
  EXPECT_EQ(path.front(), start);
  EXPECT_NEAR(path[1].x, 2.0, 0.01);
  EXPECT_NEAR(path[1].y, 4.0 - params.robot_radius_m - params.clearance_m, 0.01);
  EXPECT_EQ(path.back(), goal);
  for (std::size_t i = 0; i + 1 < path.size(); ++i) EXPECT_FALSE(crosses_solid(f, path[i], path[i + 1]));
  EXPECT_NEAR(near_wall.distance_to(goal), 1.8, 0.01);
  // In the pocket: the nearest point of the goal region lies in the room, through two walls.
  // No move out clears the walls, so nothing is reachable (it used to drive through them).
  FreeSpaceGraph pocket(params);
  const core::Vec2 trapped{2.0, 4.3};
  pocket.build(f, trapped);
  EXPECT_FALSE(pocket.safe(trapped));
  ASSERT_TRUE(pocket.nearest_goal(trapped).has_value());
  EXPECT_TRUE(crosses_solid(f, trapped, *pocket.nearest_goal(trapped)));
  EXPECT_TRUE(pocket.path_to(goal).empty());
  EXPECT_EQ(pocket.distance_to(goal), FreeSpaceGraph::kUnreachable);
}

TEST(FreeSpaceGraph, SamplesLieInTheShrunkRegion) {
  const PathParams params;
  FreeSpaceGraph g(params);
  g.build(square(1.0, S, S, S, S), {0.0, 0.0});
  const double h = 1.0 - params.robot_radius_m - params.clearance_m;
  std::mt19937_64 rng(3);
  double extent = 0.0;
  for (int k = 0; k < 500; ++k) {
    const std::optional<core::Vec2> q = g.sample(rng);
    ASSERT_TRUE(q.has_value());
    EXPECT_LE(std::abs(q->x), h + 1e-3);
    EXPECT_LE(std::abs(q->y), h + 1e-3);
    EXPECT_TRUE(g.goal_region_contains(*q));
    extent = std::max({extent, std::abs(q->x), std::abs(q->y)});
  }
  EXPECT_GT(extent, 0.9 * h);  // the samples fill the region
  // Narrower than the robot: nowhere to go.
  FreeSpaceGraph narrow(PathParams{});
  narrow.build(square(0.2, S, S, S, S), {0.0, 0.0});
  EXPECT_TRUE(narrow.empty());
  EXPECT_FALSE(narrow.sample(rng).has_value());
}

TEST(Termination, NoFreeEdgeLongerThanTheThreshold) {
  PlannerParams p;
  NbvPlanner closed(p);
  EXPECT_EQ(closed.plan(square(2.0, S, S, S, S), {0.0, 0.0}).status, PlanStatus::kComplete);
  // A 4 m free edge remains: not complete.
  NbvPlanner open(p);
  EXPECT_NE(open.plan(square(2.0, F, S, S, S), {0.0, 0.0}).status, PlanStatus::kComplete);
  // A 0.4 m doorway-sized gap of free edge is below the 0.5 m threshold.
  layout::SafeRegion gap;
  gap.rings.push_back(ring({{2, -2}, {2, -0.2}, {2, 0.2}, {2, 2}, {-2, 2}, {-2, -2}}, {S, F, S, S, S, S}));
  NbvPlanner small(p);
  EXPECT_EQ(small.plan(gap, {0.0, 0.0}).status, PlanStatus::kComplete);
  FrontierPlanner frontier(p, FrontierStrategy::kNearest);
  EXPECT_EQ(frontier.plan(gap, {0.0, 0.0}, {}).status, PlanStatus::kComplete);
}

TEST(FrontierPlanner, NearestAndExploreLitePickDifferentFrontiers) {
  // Corridor [0, 12] x [0, 2]: a 2 m opening at x = 0 (near the robot) and
  // a long free edge (8 m, the top from x = 4 to 12) farther away.
  layout::SafeRegion f;
  f.rings.push_back(ring({{0, 0}, {12, 0}, {12, 2}, {4, 2}, {0, 2}}, {S, S, F, S, F}));
  PlannerParams p;
  const core::Vec2 robot{1.5, 1.0};
  FrontierPlanner nearest(p, FrontierStrategy::kNearest);
  const Plan n = nearest.plan(f, robot, {});
  ASSERT_EQ(n.status, PlanStatus::kGoal);
  EXPECT_NEAR(n.gain_m, 2.0, 1e-6);
  EXPECT_LT(n.goal.x, 1.0);
  FrontierPlanner lite(p, FrontierStrategy::kExploreLite);
  const Plan l = lite.plan(f, robot, {});
  ASSERT_EQ(l.status, PlanStatus::kGoal);
  EXPECT_NEAR(l.gain_m, 8.0, 1e-6);  // 3 * 2.5 - 8 < 3 * 1.5 - 2
  // Once the robot has sensed at the near goal it is blacklisted: another
  // point of the same frontier is tried, and when the whole frontier is
  // covered the far one is chosen.
  std::vector<core::Vec2> visited{n.goal};
  const Plan again = nearest.plan(f, robot, visited);
  ASSERT_EQ(again.status, PlanStatus::kGoal);
  EXPECT_GE(core::norm(again.goal - n.goal), p.frontier.blacklist_radius_m);
  for (double y = 0.0; y <= 2.0; y += 0.1) visited.push_back({0.35, y});
  const Plan far = nearest.plan(f, robot, visited);
  ASSERT_EQ(far.status, PlanStatus::kGoal);
  EXPECT_NEAR(far.gain_m, 8.0, 1e-6);
}

}  // namespace
}  // namespace nbvscout::nbv
