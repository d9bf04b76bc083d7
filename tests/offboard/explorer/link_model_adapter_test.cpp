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

// A hall wider than the laser's range: no beam met anything, and the
// robot says so with open sectors. Where a sector says so, f reaches R;
// beyond it the beams carry no reading, and the field of view's edge there
// bounds f by its spiral. Without the sectors the scan says nothing.
TEST(LinkModelAdapter, AnOpenSectorIsFreeUpToR) {
  link::LocalModel lm;
  lm.sensor = link::SensorParams{std::numbers::pi, 0.0, 8.0, 60.0 * layout::kDegree};
  LinkModelAdapter adapter(layout::LocalModelParams{}, 0.5 * layout::kDegree);
  layout::LocalModel m;
  const auto reach = [&m](double bearing) {
    double r = 0.0;  // f's farthest vertex within 1 deg of the bearing
    for (const core::Vec2& v : m.region) {
      if (std::abs(std::atan2(v.y, v.x) - bearing) <= layout::kDegree) r = std::max(r, core::norm(v));
    }
    return r;
  };
  ASSERT_TRUE(adapter.convert(lm, m));
  EXPECT_TRUE(m.empty());
  const float half_beam = static_cast<float>(0.25 * layout::kDegree);
  const float quarter = static_cast<float>(0.25 * std::numbers::pi);
  ASSERT_TRUE(lm.add_open_sector(link::OpenSector{-2.0F * quarter - half_beam, half_beam}));  // the right half
  ASSERT_TRUE(adapter.convert(lm, m));
  ASSERT_FALSE(m.empty());
  EXPECT_EQ(m.valid_beams, 0U);
  EXPECT_NEAR(reach(-quarter), 8.0, 0.01);
  EXPECT_NEAR(reach(-2.0 * quarter + layout::kDegree), 8.0, 0.01);
  EXPECT_LT(reach(2.0 * quarter - 10.0 * layout::kDegree), 2.0);  // the left edge's spiral
  for (const layout::EdgeLabel l : m.labels) EXPECT_NE(l, layout::EdgeLabel::kSolid);
  // The whole field of view open: the half disc of radius R.
  lm.open_sector_count = 0;
  ASSERT_TRUE(lm.add_open_sector(link::OpenSector{-2.0F * quarter - half_beam, 2.0F * quarter + half_beam}));
  ASSERT_TRUE(adapter.convert(lm, m));
  double area2 = 0.0;
  for (std::size_t i = 0; i < m.region.size(); ++i) area2 += core::cross(m.region[i], m.region[(i + 1) % m.region.size()]);
  EXPECT_NEAR(0.5 * area2, 0.5 * std::numbers::pi * 64.0, 0.01 * 0.5 * std::numbers::pi * 64.0);
  // A polyline nearer than R inside the sector still bounds f.
  const std::array<core::Point2f, 2> wall{core::Point2f{3.0F, -1.0F}, core::Point2f{3.0F, 1.0F}};
  ASSERT_TRUE(lm.add_polyline(wall));
  ASSERT_TRUE(adapter.convert(lm, m));
  EXPECT_NEAR(reach(0.0), 3.0, 0.02);
}

// A thin wall seen end-on: its faces are grazing (no polyline), its 10 cm
// end too short for the fitter, which sends that reading as an apex. The
// far wall 4 m ahead is fitted on either side of the end's shadow. The
// rebuilt f must stop at the apex (2 m ahead), not run on to the far wall
// through the thin wall.
TEST(LinkModelAdapter, AnApexIsAReadingThatBoundsTheRegion) {
  link::LocalModel lm;
  lm.sensor = link::SensorParams{std::numbers::pi, 0.0, 8.0, 60.0 * layout::kDegree};
  const std::array<core::Point2f, 2> right{core::Point2f{4.0F, -20.0F}, core::Point2f{4.0F, -0.1F}};
  const std::array<core::Point2f, 2> left{core::Point2f{4.0F, 0.1F}, core::Point2f{4.0F, 20.0F}};
  ASSERT_TRUE(lm.add_polyline(right));
  ASSERT_TRUE(lm.add_polyline(left));
  LinkModelAdapter adapter(layout::LocalModelParams{}, 0.5 * layout::kDegree);
  layout::LocalModel m;
  const auto reach_ahead = [&]() {
    double reach = 0.0;  // f's farthest vertex within 1 deg of straight ahead
    for (const core::Vec2& v : m.region) {
      if (std::abs(std::atan2(v.y, v.x)) <= layout::kDegree) reach = std::max(reach, core::norm(v));
    }
    return reach;
  };
  ASSERT_TRUE(adapter.convert(lm, m));
  EXPECT_GT(reach_ahead(), 2.5);  // through the end: the spirals of the polylines either side
  ASSERT_TRUE(lm.add_apex(core::Point2f{2.0F, 0.0F}));
  ASSERT_TRUE(adapter.convert(lm, m));
  EXPECT_NEAR(reach_ahead(), 2.0, 0.05);
  // An apex behind a polyline changes nothing.
  link::LocalModel hidden = lm;
  hidden.apex_count = 0;
  ASSERT_TRUE(hidden.add_apex(core::Point2f{6.0F, -1.0F}));
  ASSERT_TRUE(adapter.convert(hidden, m));
  double reach = 0.0;  // f's farthest vertex within 1 deg of the apex's bearing
  for (const core::Vec2& v : m.region) {
    if (std::abs(std::atan2(v.y, v.x) - std::atan2(-1.0, 6.0)) <= layout::kDegree) reach = std::max(reach, core::norm(v));
  }
  EXPECT_NEAR(reach, std::hypot(4.0, 4.0 / 6.0), 0.02);
}

}  // namespace
}  // namespace nbvscout::explorer
