#include "offboard/explorer/link_model_adapter.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <numbers>

#include "tests/offboard/explorer/session_fixture.hpp"

namespace nbvscout::explorer {
namespace {

// A 4 m x 3 m box seen from its centre, facing +x: the rebuilt safe region's
// solid edges lie on the walls, and its vertices never leave the box.
TEST(LinkModelAdapter, RebuildsTheSafeRegionOnTheWalls) {
  layout::test::Scene box;
  box.box({0, 0}, {4, 3});
  const link::LocalModel lm = test::link_model(box, {2.0, 1.5, 0.0}, {2.0, 1.5, 0.0}, 1);
  ASSERT_GT(lm.polyline_count, 0U);
  layout::LocalModelParams params;
  LinkModelAdapter adapter(params, 0.5 * layout::kDegree);
  layout::LocalModel m;
  ASSERT_TRUE(adapter.convert(lm, m));
  ASSERT_FALSE(m.empty());
  EXPECT_GT(m.valid_beams, 300U);
  std::size_t solid = 0;
  for (std::size_t i = 0; i < m.region.size(); ++i) {
    const core::Vec2 p = m.region[i] + core::Vec2{2.0, 1.5};  // sensor at (2, 1.5) facing +x
    EXPECT_GE(p.x, -0.02);
    EXPECT_LE(p.x, 4.02);
    EXPECT_GE(p.y, -0.02);
    EXPECT_LE(p.y, 3.02);
    if (m.labels[i] != layout::EdgeLabel::kSolid) continue;
    ++solid;
    const double to_wall = std::min({std::abs(p.x - 4.0), std::abs(p.y), std::abs(p.y - 3.0)});
    EXPECT_NEAR(to_wall, 0.0, 0.02) << p.x << "," << p.y;
  }
  EXPECT_GT(solid, 3U);
  EXPECT_FALSE(m.segments.empty());
}

TEST(LinkModelAdapter, RefusesAModelWithoutASensingModel) {
  link::LocalModel lm;
  LinkModelAdapter adapter(layout::LocalModelParams{}, 0.01);
  layout::LocalModel m;
  EXPECT_FALSE(adapter.convert(lm, m));
  EXPECT_TRUE(m.empty());
}

// The robot sends its polylines to the laser's physical range. In a 10 m
// square room seen from its centre with R = 3, every beam met a wall
// beyond R: f is the half disc of radius R, all free, and no beam is a
// reading. Without the walls (no return anywhere), the scan says nothing
// and the model is empty.
TEST(LinkModelAdapter, APolylineBeyondRMakesItsBeamsFreeUpToR) {
  link::LocalModel lm;
  lm.sensor = link::SensorParams{std::numbers::pi, 0.0, 3.0, 60.0 * layout::kDegree};
  const std::array<core::Point2f, 4> walls{core::Point2f{-5.0F, -5.0F}, core::Point2f{5.0F, -5.0F},
                                           core::Point2f{5.0F, 5.0F}, core::Point2f{-5.0F, 5.0F}};
  ASSERT_TRUE(lm.add_polyline(walls));
  LinkModelAdapter adapter(layout::LocalModelParams{}, 0.5 * layout::kDegree);
  layout::LocalModel m;
  ASSERT_TRUE(adapter.convert(lm, m));
  ASSERT_FALSE(m.empty());
  EXPECT_EQ(m.valid_beams, 0U);
  double area2 = 0.0;
  for (std::size_t i = 0; i < m.region.size(); ++i) {
    EXPECT_NE(m.labels[i], layout::EdgeLabel::kSolid);
    EXPECT_LE(core::norm(m.region[i]), 3.0 + 1e-6);
    area2 += core::cross(m.region[i], m.region[(i + 1) % m.region.size()]);
  }
  EXPECT_NEAR(0.5 * area2, 0.5 * std::numbers::pi * 9.0, 0.01 * 0.5 * std::numbers::pi * 9.0);
  link::LocalModel blind;
  blind.sensor = lm.sensor;
  ASSERT_TRUE(adapter.convert(blind, m));
  EXPECT_TRUE(m.empty());
}

}  // namespace
}  // namespace nbvscout::explorer
