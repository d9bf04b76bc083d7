// WallDeviation on hand-made input: a 4 m x 3 m room and layouts whose
// walls are off by known amounts, in a layout frame rotated and shifted
// from the map's by the start pose.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "sim/explore_bench/wall_deviation.hpp"

namespace {

using nbvscout::explore_bench::WallDeviation;
using nbvscout::layout::EdgeLabel;
using nbvscout::layout::LabelledRing;
using nbvscout::layout::LayoutModel;
using nbvscout::core::Pose2;
using nbvscout::core::Vec2;

nbvscout::world::FloorPlan room() {
  const std::vector<nbvscout::world::Ring> rings = {{{0.0, 0.0}, {4.0, 0.0}, {4.0, 3.0}, {0.0, 3.0}}};
  return nbvscout::world::FloorPlan::from_rings(rings, "room");
}

// The map-frame ring `map_pts` as a layout ring seen from `start`.
LabelledRing layout_ring(const nbvscout::core::Pose2& start, const std::vector<nbvscout::core::Vec2>& map_pts, const std::vector<EdgeLabel>& labels) {
  LabelledRing r;
  const double c = std::cos(start.theta);
  const double s = std::sin(start.theta);
  for (const nbvscout::core::Vec2& p : map_pts) {
    const double dx = p.x - start.x;
    const double dy = p.y - start.y;
    r.path.push_back({static_cast<ClipperLib::cInt>(std::lround((c * dx + s * dy) * 1000.0)),
                      static_cast<ClipperLib::cInt>(std::lround((-s * dx + c * dy) * 1000.0))});
  }
  r.labels = labels;
  return r;
}

TEST(WallDeviation, MeasuresTheLargestOffsetOfTheSolidEdgesOnly) {
  const nbvscout::world::FloorPlan plan = room();
  const nbvscout::core::Pose2 start{1.0, 0.5, std::numbers::pi / 2.0};
  LayoutModel model;
  // The right wall 3 cm inside the room; the top edge free and 1 m inside (ignored).
  model.region.rings.push_back(layout_ring(start, {{0.0, 0.0}, {3.97, 0.0}, {3.97, 2.0}, {0.0, 2.0}},
                                           {EdgeLabel::kSolid, EdgeLabel::kSolid, EdgeLabel::kFree, EdgeLabel::kSolid}));
  const WallDeviation d(plan, start, 0.02);
  const auto r = d.measure(model, 0.05);
  EXPECT_NEAR(r.max_m, 0.03, 1e-3);
  EXPECT_NEAR(r.worst.x, 3.97, 1e-3);
  EXPECT_NEAR(r.solid_length_m, 3.97 + 2.0 + 2.0, 1e-3);
  EXPECT_NEAR(r.beyond_m, 0.0, 1e-9);
  EXPECT_GE(r.samples, 390U);
  // Beyond the tolerance, the length that is out is counted.
  const auto strict = d.measure(model, 0.02);
  // (less the 2 cm next to the bottom wall, and one sample step)
  EXPECT_NEAR(strict.beyond_m, 2.0 - 0.02 - 0.02, 0.005);
}

TEST(WallDeviation, AWrongStartPoseShowsAsOffsetWalls) {
  const nbvscout::world::FloorPlan plan = room();
  const nbvscout::core::Pose2 start{1.0, 0.5, 0.0};
  LayoutModel model;
  const std::vector<EdgeLabel> solid(4, EdgeLabel::kSolid);
  model.region.rings.push_back(layout_ring(start, {{0.0, 0.0}, {4.0, 0.0}, {4.0, 3.0}, {0.0, 3.0}}, solid));
  EXPECT_NEAR(WallDeviation(plan, start, 0.02).measure(model, 0.05).max_m, 0.0, 1e-3);
  EXPECT_NEAR(WallDeviation(plan, {1.08, 0.5, 0.0}, 0.02).measure(model, 0.05).max_m, 0.08, 1e-3);
  // A 2 degree yaw error moves the far corner by about 4 m * 0.035.
  EXPECT_GT(WallDeviation(plan, {1.0, 0.5, 0.035}, 0.02).measure(model, 0.05).max_m, 0.05);
}

TEST(WallDeviation, AnEmptyLayoutHasNoSamples) {
  const nbvscout::world::FloorPlan plan = room();
  const LayoutModel empty;
  const auto r = WallDeviation(plan, {}, 0.02).measure(empty, 0.05);
  EXPECT_EQ(r.samples, 0U);
  EXPECT_EQ(r.solid_length_m, 0.0);
}

}  // namespace
