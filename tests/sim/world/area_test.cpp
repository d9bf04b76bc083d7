// Ground-truth reachable area and the coverage metric on hand-made maps with
// hand-computed values: a disc of radius r loses (1 - pi/4) r^2 at every
// convex corner of the free space; a door narrower than the disc cuts the
// second room off but lets the disc bulge into the door by a circular
// segment. Clipper draws arcs as chords within 0.25 mm, so an opened area is
// short by about (2/3) 0.25 mm * (pi/2) r per rounded corner: the tolerances
// below allow 2e-3 m^2.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "sim/world/reachable_area.hpp"
#include "tests/support/worlds.hpp"

namespace nbvscout::world {
namespace {

constexpr double kPi = std::numbers::pi;
double corner_loss(double r) { return (1.0 - kPi / 4.0) * r * r; }

class TwoRooms : public ::testing::Test {
 protected:
  std::vector<Ring> rings{test::two_rooms(1.0, 2.0)};
  FloorPlan plan = FloorPlan::from_rings(rings, "two rooms");
  std::string error;
};

TEST_F(TwoRooms, SensorPointReachesBothRooms) {
  EXPECT_NEAR(plan.free_area_m2(), 25.0, 1e-9);
  const auto area = ReachableArea::compute(plan, {1.0, 1.0}, 0.0, error);
  ASSERT_TRUE(area) << error;
  EXPECT_NEAR(area->area_m2(), 25.0, 1e-9);
  EXPECT_TRUE(area->contains({8.0, 2.5}));
  EXPECT_FALSE(area->contains({4.5, 0.5}));  // inside the wall
}

TEST_F(TwoRooms, SmallDiscLosesOnlyTheEightConvexCorners) {
  const auto area = ReachableArea::compute(plan, {1.0, 1.0}, 0.3, error);
  ASSERT_TRUE(area) << error;
  EXPECT_NEAR(area->area_m2(), 25.0 - 8.0 * corner_loss(0.3), 2e-3);
  EXPECT_TRUE(area->contains({8.0, 2.5}));
  EXPECT_FALSE(area->contains({0.02, 0.02}));  // the corner the disc cannot fill
}

TEST_F(TwoRooms, DoorNarrowerThanTheDiscCutsTheSecondRoomOff) {
  // Door 1 m, disc 0.6 m: room A with its 4 corners lost, plus the segment of
  // the disc that touches both door corners, cut by the chord x = 4.
  const double r = 0.6;
  const double d = std::sqrt(r * r - 0.25);
  const double segment = r * r * std::acos(d / r) - d * 0.5;
  const auto area = ReachableArea::compute(plan, {1.0, 1.5}, r, error);
  ASSERT_TRUE(area) << error;
  EXPECT_NEAR(area->area_m2(), 12.0 - 4.0 * corner_loss(r) + segment, 2e-3);
  EXPECT_FALSE(area->contains({7.0, 1.5}));
  EXPECT_TRUE(area->contains({4.2, 1.5}));
  EXPECT_FALSE(area->contains({4.3, 1.5}));
  // From room B it is the mirror image.
  const auto other = ReachableArea::compute(plan, {7.0, 1.5}, r, error);
  ASSERT_TRUE(other) << error;
  EXPECT_NEAR(other->area_m2(), area->area_m2(), 1e-3);
}

TEST_F(TwoRooms, CoverageIsTheShareOfTheGroundTruthInsideF) {
  const auto point = ReachableArea::compute(plan, {1.0, 1.0}, 0.0, error);
  ASSERT_TRUE(point) << error;
  const std::vector<Ring> left_half{test::box(0, 0, 2, 3)};
  EXPECT_NEAR(point->area_inside_m2(left_half), 6.0, 1e-9);
  EXPECT_NEAR(point->fraction_inside(left_half), 6.0 / 25.0, 1e-9);
  // F reaching outside the free space counts only where it overlaps it.
  const std::vector<Ring> big{test::box(-5, -5, 4.5, 10)};
  EXPECT_NEAR(point->area_inside_m2(big), 12.5, 1e-9);
  // Fill rules: two overlapping boxes are [0,3]x[0,3] under non-zero and
  // [0,1]x[0,3] + [2,3]x[0,3] under even-odd.
  const std::vector<Ring> two{test::box(0, 0, 2, 3), test::box(1, 0, 3, 3)};
  EXPECT_NEAR(point->area_inside_m2(two, PolygonFill::kNonZero), 9.0, 1e-9);
  EXPECT_NEAR(point->area_inside_m2(two, PolygonFill::kEvenOdd), 6.0, 1e-9);
  // A hole in F (clockwise or not, under even-odd) is not covered.
  Ring hole = test::box(0.5, 0.5, 1.5, 1.5);
  const std::vector<Ring> with_hole{test::box(0, 0, 2, 3), hole};
  EXPECT_NEAR(point->area_inside_m2(with_hole), 5.0, 1e-9);
  // With the disc: F = the left half of room A holds 6 m^2 less 2 corners.
  const auto disc = ReachableArea::compute(plan, {1.0, 1.0}, 0.3, error);
  ASSERT_TRUE(disc) << error;
  EXPECT_NEAR(disc->fraction_inside(left_half), (6.0 - 2.0 * corner_loss(0.3)) / disc->area_m2(), 1e-4);
  EXPECT_NEAR(disc->fraction_inside(disc->rings()), 1.0, 1e-9);
  EXPECT_EQ(disc->fraction_inside({}), 0.0);
}

TEST_F(TwoRooms, StartsWhereTheDiscDoesNotFitAreErrors) {
  EXPECT_FALSE(ReachableArea::compute(plan, {4.5, 0.5}, 0.3, error));  // in the wall
  EXPECT_NE(error.find("does not fit"), std::string::npos);
  EXPECT_FALSE(ReachableArea::compute(plan, {0.1, 1.5}, 0.3, error));  // too close to it
  EXPECT_FALSE(ReachableArea::compute(plan, {20.0, 1.5}, 0.0, error));  // outside
  EXPECT_FALSE(ReachableArea::compute(plan, {1.0, 1.0}, -1.0, error));
}

TEST_F(TwoRooms, SuggestedStartHasTheLargestClearance) {
  const auto start = suggest_start(plan, 0.3);
  ASSERT_TRUE(start);
  // The rooms' centres have 1.5 m of clearance, the best there is.
  EXPECT_TRUE(plan.is_free(*start));
  EXPECT_FALSE(plan.index().touches(*start, *start, 1.45));
  EXPECT_NEAR(start->y, 1.5, 0.05);
}

TEST_F(TwoRooms, SuggestedStartIsCappedAtTheGivenClearance) {
  // Each room's centre has 1.5 m of clearance; capped at 0.8 m the start is
  // a point of the rooms exactly 0.8 m from the nearest wall.
  const auto start = suggest_start(plan, 0.3, 0.8);
  ASSERT_TRUE(start);
  EXPECT_TRUE(plan.is_free(*start));
  EXPECT_FALSE(plan.index().touches(*start, *start, 0.78));
  EXPECT_TRUE(plan.index().touches(*start, *start, 0.82));
}

TEST(ReachableArea, IslandsAndNestedFreeSpace) {
  // A 10 x 10 room with a 2 x 2 pillar, and inside the pillar a 1 x 1 free
  // pocket that nothing reaches.
  const std::vector<Ring> rings{test::box(0, 0, 10, 10), test::box(4, 4, 6, 6), test::box(4.5, 4.5, 5.5, 5.5)};
  const FloorPlan plan = FloorPlan::from_rings(rings, "pillar");
  EXPECT_NEAR(plan.free_area_m2(), 100.0 - 4.0 + 1.0, 1e-9);
  EXPECT_TRUE(plan.is_free({5.0, 5.0}));
  EXPECT_FALSE(plan.is_free({4.2, 5.0}));
  std::string error;
  const auto outside = ReachableArea::compute(plan, {1.0, 1.0}, 0.0, error);
  ASSERT_TRUE(outside) << error;
  EXPECT_NEAR(outside->area_m2(), 96.0, 1e-9);
  const auto pocket = ReachableArea::compute(plan, {5.0, 5.0}, 0.0, error);
  ASSERT_TRUE(pocket) << error;
  EXPECT_NEAR(pocket->area_m2(), 1.0, 1e-9);
  // The disc loses the room's 4 corners; the pillar's corners are convex
  // obstacles (reflex for the free space) and cost nothing.
  const auto disc = ReachableArea::compute(plan, {1.0, 1.0}, 0.25, error);
  ASSERT_TRUE(disc) << error;
  EXPECT_NEAR(disc->area_m2(), 96.0 - 4.0 * corner_loss(0.25), 2e-3);
}

}  // namespace
}  // namespace nbvscout::world
