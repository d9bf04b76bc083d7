// Ray casting and the LMS sensor model on hand-made worlds: exact ranges,
// field of view, min/max range, the incidence limit (dropout and grazing
// noise), seeded Gaussian noise, bad calls, and the grid walk against a
// brute-force cast over random walls.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>
#include <vector>

#include "sim/world/simulated_laser.hpp"
#include "tests/support/worlds.hpp"

namespace nbvscout::world {
namespace {

constexpr double kPi = std::numbers::pi;

LaserParams exact_params() {
  LaserParams p;
  p.range_sigma_m = 0.0;
  p.grazing_range_sigma_m = 0.0;
  p.max_range_m = 8.0;
  p.incidence_limit_rad = kPi / 2.0;
  return p;
}

TEST(Raycast, RangesInASquareRoom) {
  const FloorPlan plan = test::room(0, 0, 10, 10);
  ASSERT_EQ(plan.wall_count(), 4U);
  SimulatedLaser laser(plan.index(), exact_params());
  const std::vector<double> bearings{0.0, kPi / 2, -kPi / 2, kPi / 4, -kPi / 4, std::atan2(2.0, 5.0)};
  std::vector<float> ranges(bearings.size());
  laser.cast({5.0, 5.0, 0.0}, bearings, ranges);
  EXPECT_NEAR(ranges[0], 5.0, 1e-5);
  EXPECT_NEAR(ranges[1], 5.0, 1e-5);
  EXPECT_NEAR(ranges[2], 5.0, 1e-5);
  EXPECT_NEAR(ranges[3], 5.0 * std::sqrt(2.0), 1e-5);
  EXPECT_NEAR(ranges[4], 5.0 * std::sqrt(2.0), 1e-5);
  EXPECT_NEAR(ranges[5], std::hypot(5.0, 2.0), 1e-5);
  // The sensor's yaw turns the beams: facing +y, bearing 0 hits y = 10 from y = 3.
  laser.cast({5.0, 3.0, kPi / 2}, bearings, ranges);
  EXPECT_NEAR(ranges[0], 7.0, 1e-5);
  EXPECT_NEAR(ranges[1], 5.0, 1e-5);  // bearing +90 deg now points to -x
  EXPECT_EQ(laser.counters().beams, 12U);
}

TEST(Raycast, MaxRangeMinRangeAndFieldOfView) {
  const FloorPlan plan = test::room(0, 0, 20, 4);
  LaserParams p = exact_params();
  p.min_range_m = 1.5;
  p.max_range_m = 8.0;
  p.field_of_view_rad = kPi;
  SimulatedLaser laser(plan.index(), p);
  // From (2, 1): ahead the wall is 18 m away (> R), left 3 m, right 1 m (< r),
  // behind 2 m but outside the 180 deg field of view.
  const std::vector<double> bearings{0.0, kPi / 2, -kPi / 2, kPi, 0.9 * kPi / 2};
  std::vector<float> ranges(bearings.size());
  laser.cast({2.0, 1.0, 0.0}, bearings, ranges);
  EXPECT_TRUE(std::isinf(ranges[0]) && ranges[0] > 0.0F);  // no object within range
  EXPECT_NEAR(ranges[1], 3.0, 1e-5);
  EXPECT_TRUE(std::isnan(ranges[2]));
  EXPECT_TRUE(std::isnan(ranges[3]));
  EXPECT_NEAR(ranges[4], 3.0 / std::sin(0.9 * kPi / 2), 1e-5);
  EXPECT_EQ(laser.counters().outside_fov, 1U);
  EXPECT_EQ(laser.counters().no_return, 1U);
  EXPECT_EQ(laser.counters().beyond_range, 1U);
  EXPECT_EQ(laser.counters().returns, 2U);
  // A hit just inside R returns, just beyond does not.
  const std::vector<double> ahead{0.0};
  std::vector<float> one(1);
  laser.cast({12.1, 1.0, 0.0}, ahead, one);
  EXPECT_NEAR(one[0], 7.9, 1e-5);
  laser.cast({11.9, 1.0, 0.0}, ahead, one);
  EXPECT_TRUE(std::isinf(one[0]) && one[0] > 0.0F);
}

// A long corridor x in [0, 10]: from (5, 0) a beam at bearing b hits the wall
// x = 10 at incidence |b| and range 5 / cos(b).
TEST(Raycast, IncidenceBeyondEtaDropsTheBeam) {
  const FloorPlan plan = test::room(0, -100, 10, 100);
  LaserParams p = exact_params();
  p.max_range_m = 30.0;
  p.incidence_limit_rad = 60.0 * kPi / 180.0;
  p.grazing_dropout_probability = 1.0;
  SimulatedLaser laser(plan.index(), p);
  std::vector<double> bearings;
  for (double deg = -80.0; deg <= 80.0; deg += 5.0) bearings.push_back(deg * kPi / 180.0);
  std::vector<float> ranges(bearings.size());
  laser.cast({5.0, 0.0, 0.0}, bearings, ranges);
  for (std::size_t i = 0; i < bearings.size(); ++i) {
    const double deg = std::abs(bearings[i]) * 180.0 / kPi;
    if (deg < 60.0 - 1e-9) {
      EXPECT_NEAR(ranges[i], 5.0 / std::cos(bearings[i]), 1e-4) << deg;
    } else if (deg > 60.0 + 1e-9) {
      EXPECT_TRUE(std::isnan(ranges[i])) << deg;
    }
  }
  EXPECT_EQ(laser.counters().grazing_dropouts, 8U);  // 65..80 deg on both sides
  // exact() still sees the wall there: the dropout is the sensor model's.
  const RayHit hit = laser.exact({5.0, 0.0, 0.0}, 70.0 * kPi / 180.0);
  ASSERT_TRUE(hit.hit);
  EXPECT_NEAR(hit.range, 5.0 / std::cos(70.0 * kPi / 180.0), 1e-9);
  EXPECT_NEAR(hit.cos_incidence, std::cos(70.0 * kPi / 180.0), 1e-9);
}

double mean(const std::vector<double>& v) {
  double s = 0.0;
  for (double x : v) s += x;
  return s / static_cast<double>(v.size());
}
double stddev(const std::vector<double>& v) {
  const double m = mean(v);
  double s = 0.0;
  for (double x : v) s += (x - m) * (x - m);
  return std::sqrt(s / static_cast<double>(v.size() - 1));
}

TEST(Raycast, GaussianNoiseAndGrazingNoise) {
  const FloorPlan plan = test::room(0, -100, 10, 100);
  LaserParams p = exact_params();
  p.max_range_m = 30.0;
  p.range_sigma_m = 0.02;
  p.incidence_limit_rad = 60.0 * kPi / 180.0;
  p.grazing_dropout_probability = 0.5;
  p.grazing_range_sigma_m = 0.2;
  p.seed = 42;
  SimulatedLaser laser(plan.index(), p);
  const double graze = 70.0 * kPi / 180.0;
  const std::vector<double> bearings{0.0, graze};
  std::vector<float> ranges(2);
  std::vector<double> head_on;
  std::vector<double> grazing;
  constexpr int kScans = 4000;
  for (int i = 0; i < kScans; ++i) {
    laser.cast({5.0, 0.0, 0.0}, bearings, ranges);
    head_on.push_back(ranges[0]);
    if (!std::isnan(ranges[1])) grazing.push_back(ranges[1]);
  }
  // Mean within 4 standard errors, standard deviation within 6 %.
  EXPECT_NEAR(mean(head_on), 5.0, 4.0 * 0.02 / std::sqrt(kScans));
  EXPECT_NEAR(stddev(head_on), 0.02, 0.06 * 0.02);
  const double r_graze = 5.0 / std::cos(graze);
  const double kept = static_cast<double>(grazing.size()) / kScans;
  EXPECT_NEAR(kept, 0.5, 4.0 * std::sqrt(0.25 / kScans));
  EXPECT_NEAR(mean(grazing), r_graze, 4.0 * 0.2 / std::sqrt(static_cast<double>(grazing.size())));
  EXPECT_NEAR(stddev(grazing), 0.2, 0.08 * 0.2);
  EXPECT_EQ(laser.counters().grazing_returns + laser.counters().grazing_dropouts, static_cast<unsigned>(kScans));
}

TEST(Raycast, SameSeedSameScanOtherSeedOtherScan) {
  const FloorPlan plan = test::room(0, 0, 10, 10);
  LaserParams p;
  p.range_sigma_m = 0.01;
  std::vector<float> a(361);
  std::vector<float> b(361);
  std::vector<float> c(361);
  SimulatedLaser la(plan.index(), p);
  SimulatedLaser lb(plan.index(), p);
  p.seed = 2;
  SimulatedLaser lc(plan.index(), p);
  const core::Pose2 pose{3.0, 4.0, 0.3};
  la.cast_regular(pose, -kPi / 2, kPi / 360, a);
  lb.cast_regular(pose, -kPi / 2, kPi / 360, b);
  lc.cast_regular(pose, -kPi / 2, kPi / 360, c);
  std::size_t same = 0;
  std::size_t differ = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (std::isnan(a[i])) continue;
    EXPECT_EQ(a[i], b[i]);
    same += a[i] == b[i] ? 1U : 0U;
    differ += a[i] != c[i] ? 1U : 0U;
  }
  EXPECT_GT(same, 300U);
  EXPECT_GT(differ, 300U);
  la.reseed(1);
  la.cast_regular(pose, -kPi / 2, kPi / 360, c);
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (!std::isnan(b[i])) {
      EXPECT_EQ(c[i], b[i]);
    }
  }
}

TEST(Raycast, CastRegularMatchesCastWithBearings) {
  const FloorPlan plan = test::room(0, 0, 6, 4);
  SimulatedLaser laser(plan.index(), exact_params());
  std::vector<double> bearings(181);
  for (std::size_t i = 0; i < bearings.size(); ++i) bearings[i] = -kPi / 2 + static_cast<double>(i) * kPi / 180;
  std::vector<float> a(181);
  std::vector<float> b(181);
  laser.cast({1.0, 1.0, 0.7}, bearings, a);
  laser.cast_regular({1.0, 1.0, 0.7}, -kPi / 2, kPi / 180, b);
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (std::isnan(a[i])) {
      EXPECT_TRUE(std::isnan(b[i]));
    } else {
      EXPECT_NEAR(a[i], b[i], 1e-5);
    }
  }
}

TEST(Raycast, BadCallsFillNaNAndAreCounted) {
  const FloorPlan plan = test::room(0, 0, 6, 4);
  SimulatedLaser laser(plan.index(), exact_params());
  std::vector<double> bearings{0.0, 0.1};
  std::vector<float> ranges(3, 1.0F);
  laser.cast({1.0, 1.0, 0.0}, bearings, ranges);
  for (float r : ranges) EXPECT_TRUE(std::isnan(r));
  std::vector<float> two(2, 1.0F);
  laser.cast({std::nan(""), 1.0, 0.0}, bearings, two);
  for (float r : two) EXPECT_TRUE(std::isnan(r));
  laser.cast_regular({1.0, 1.0, 0.0}, std::nan(""), 0.1, two);
  EXPECT_EQ(laser.counters().bad_calls, 3U);
  // The laser still works afterwards.
  laser.cast({1.0, 1.0, 0.0}, bearings, two);
  EXPECT_NEAR(two[0], 5.0, 1e-5);
}

TEST(Raycast, SensorParamsAreValidated) {
  EXPECT_EQ(validate(LaserParams{}), LaserParamError::kOk);
  LaserParams p;
  p.max_range_m = 0.0;
  EXPECT_EQ(validate(p), LaserParamError::kRanges);
  p = {};
  p.incidence_limit_rad = 2.0;
  EXPECT_EQ(validate(p), LaserParamError::kIncidence);
  p = {};
  p.grazing_dropout_probability = 1.5;
  EXPECT_EQ(validate(p), LaserParamError::kDropout);
  p = {};
  p.range_sigma_m = -0.1;
  EXPECT_EQ(validate(p), LaserParamError::kSigma);
  p = {};
  p.field_of_view_rad = 0.0;
  EXPECT_EQ(validate(p), LaserParamError::kFieldOfView);
  EXPECT_NE(describe(LaserParamError::kRanges).find("max_range_m"), std::string_view::npos);
}

// The grid walk must find exactly the nearest of all walls, whatever the
// cell size: random wall soups against a brute-force loop over every wall.
TEST(Raycast, GridWalkEqualsBruteForce) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> coord(0.0, 20.0);
  std::uniform_real_distribution<double> length(0.05, 4.0);
  std::uniform_real_distribution<double> angle(-kPi, kPi);
  std::vector<Segment> walls;
  for (int i = 0; i < 300; ++i) {
    const core::Vec2 a{coord(rng), coord(rng)};
    const double l = length(rng);
    const double t = angle(rng);
    walls.push_back({a, a + l * core::Vec2{std::cos(t), std::sin(t)}});
  }
  for (const double cell : {0.2, 0.7, 3.0, 50.0}) {
    const WallIndex grid(walls, cell);
    std::size_t hits = 0;
    for (int k = 0; k < 3000; ++k) {
      // Origins also outside the walls' box, ranges short and long.
      const core::Vec2 o{coord(rng) * 1.4 - 4.0, coord(rng) * 1.4 - 4.0};
      const double t = angle(rng);
      const core::Vec2 d{std::cos(t), std::sin(t)};
      const double max_range = k % 2 == 0 ? 3.0 : 40.0;
      double best = 1e300;
      for (const Segment& s : walls) {
        const core::Vec2 e = s.b - s.a;
        const double den = cross(d, e);
        if (den == 0.0) continue;
        const double tt = cross(s.a - o, e) / den;
        const double u = cross(s.a - o, d) / den;
        if (tt >= 0.0 && tt <= max_range && u >= 0.0 && u <= 1.0) best = std::min(best, tt);
      }
      const RayHit hit = grid.raycast(o, d, max_range);
      ASSERT_EQ(hit.hit, best < 1e300) << "cell " << cell << " ray " << k;
      if (hit.hit) {
        ++hits;
        EXPECT_NEAR(hit.range, best, 1e-9) << "cell " << cell << " ray " << k;
      }
    }
    EXPECT_GT(hits, 1000U);
  }
}

}  // namespace
}  // namespace nbvscout::world
