// A fitted scan to the link's LocalModel (onboard/fit_link), the conversion
// the robot sends and `nbvscout layout` replays: every polyline of two or
// more vertices in order, the scan's field of view with the given r, R and
// eta, the stamp and odometry given. (A FitResult never exceeds the model's
// capacity: tests/onboard/app/scan_to_link_test.cpp shows the largest fits.)
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <limits>
#include <memory>
#include <numbers>

#include "onboard/fit_link/fit_to_link.hpp"

namespace nbvscout::fit_link {
namespace {

std::unique_ptr<core::Scan> scan_of(std::uint16_t beams, double fov) {
  auto s = std::make_unique<core::Scan>();
  s->count = beams;
  s->angle_min = static_cast<float>(-0.5 * fov);
  s->angle_increment = static_cast<float>(fov / (beams - 1));
  return s;
}

void add(fit::FitResult& f, std::size_t vertices, float x) {
  const auto begin = static_cast<std::uint16_t>(f.vertices.size());
  for (std::size_t v = 0; v < vertices; ++v) ASSERT_TRUE(f.vertices.push_back(core::Point2f{x, 0.25F * static_cast<float>(v)}));
  ASSERT_TRUE(f.polylines.push_back(fit::Polyline{0, 1, begin, static_cast<std::uint16_t>(vertices)}));
}

TEST(FitToLink, CopiesThePolylinesWithThePoseStampAndSensingModel) {
  const auto s = scan_of(181, std::numbers::pi);
  auto f = std::make_unique<fit::FitResult>();
  add(*f, 3, 1.0F);
  add(*f, 1, 2.0F);  // a single vertex is no polyline: left out
  add(*f, 2, 3.0F);
  auto m = std::make_unique<link::LocalModel>();
  m->apex_count = 7;
  m->model_seq = 9;
  ASSERT_TRUE(to_local_model(*s, *f, 4.5, core::Pose2{1.0, -2.0, 0.25}, SensingLimits{0.1, 7.5, 0.9}, 2, *m));
  EXPECT_EQ(m->model_seq, 0U);
  EXPECT_EQ(m->apex_count, 0U);  // nothing discarded
  EXPECT_EQ(m->view_stop, 2);
  EXPECT_NEAR(m->stamp_s, 4.5, 1e-12);
  EXPECT_NEAR(m->odometry.y, -2.0, 1e-12);
  EXPECT_NEAR(m->odometry.theta, 0.25, 1e-12);
  EXPECT_NEAR(m->sensor.fov_rad, std::numbers::pi, 1e-6);
  EXPECT_NEAR(m->sensor.min_range_m, 0.1, 1e-12);
  EXPECT_NEAR(m->sensor.max_range_m, 7.5, 1e-12);
  EXPECT_NEAR(m->sensor.max_incidence_rad, 0.9, 1e-12);
  ASSERT_EQ(m->polyline_count, 2);
  EXPECT_EQ(m->vertex_count, 5);
  const auto second = m->polyline(1);
  ASSERT_EQ(second.size(), 2U);
  EXPECT_FLOAT_EQ(second[1].x, 3.0F);
  EXPECT_FLOAT_EQ(second[1].y, 0.25F);
}

// The readings the fitter left out go as apexes: the first and last of each
// run of consecutive discarded beams (one for a run of one), in the sensor
// frame, in bearing order.
TEST(FitToLink, SendsTheEndsOfEachRunOfDiscardedBeamsAsApexes) {
  const auto s = scan_of(181, std::numbers::pi);  // 1 deg beams, beam 90 straight ahead
  constexpr std::array<std::uint16_t, 6> kDiscarded{10, 11, 12, 90, 120, 121};
  auto f = std::make_unique<fit::FitResult>();
  for (const std::uint16_t b : kDiscarded) {
    s->range[b] = 2.0F;
    ASSERT_TRUE(f->discarded.push_back(b));
  }
  auto m = std::make_unique<link::LocalModel>();
  EXPECT_TRUE(to_local_model(*s, *f, 0.0, core::Pose2{}, SensingLimits{}, 0, *m));
  ASSERT_EQ(m->apex_count, 5U);
  const std::array<double, 5> bearings{-80.0, -78.0, 0.0, 30.0, 31.0};
  for (std::size_t k = 0; k < bearings.size(); ++k) {
    const double b = bearings[k] * std::numbers::pi / 180.0;
    EXPECT_NEAR(m->apexes[k].x, 2.0 * std::cos(b), 1e-5) << k;
    EXPECT_NEAR(m->apexes[k].y, 2.0 * std::sin(b), 1e-5) << k;
  }
}

// Each run of beams that saw no object within range (+inf) goes as one open
// sector, widened by half a beam spacing either side; invalid beams (NaN)
// and readings are in none.
TEST(FitToLink, SendsEachRunOfBeamsWithNoObjectWithinRangeAsAnOpenSector) {
  const auto s = scan_of(181, std::numbers::pi);  // 1 deg spacing
  for (std::size_t i = 0; i < s->count; ++i) s->range[i] = 2.0F;
  const float inf = std::numeric_limits<float>::infinity();
  for (std::size_t i = 10; i <= 19; ++i) s->range[i] = inf;
  s->range[20] = std::nanf("");
  s->range[21] = inf;
  s->range[180] = inf;
  auto f = std::make_unique<fit::FitResult>();
  auto m = std::make_unique<link::LocalModel>();
  m->open_sector_count = 5;
  ASSERT_TRUE(to_local_model(*s, *f, 0.0, core::Pose2{}, SensingLimits{}, 0, *m));
  ASSERT_EQ(m->open_sector_count, 3U);
  const double deg = std::numbers::pi / 180.0;
  EXPECT_NEAR(m->open_sectors[0].begin_rad, s->bearing(10) - 0.5 * deg, 1e-6);
  EXPECT_NEAR(m->open_sectors[0].end_rad, s->bearing(19) + 0.5 * deg, 1e-6);
  EXPECT_NEAR(m->open_sectors[1].begin_rad, s->bearing(21) - 0.5 * deg, 1e-6);
  EXPECT_NEAR(m->open_sectors[1].end_rad, s->bearing(21) + 0.5 * deg, 1e-6);
  EXPECT_NEAR(m->open_sectors[2].begin_rad, 0.5 * std::numbers::pi - 0.5 * deg, 1e-6);
  EXPECT_NEAR(m->open_sectors[2].end_rad, 0.5 * std::numbers::pi + 0.5 * deg, 1e-6);
  // More runs than the model holds: the first kMaxOpenSectors in bearing order.
  for (std::size_t i = 0; i < s->count; ++i) s->range[i] = i % 2 == 0 ? inf : 2.0F;
  ASSERT_TRUE(to_local_model(*s, *f, 0.0, core::Pose2{}, SensingLimits{}, 0, *m));
  ASSERT_EQ(m->open_sector_count, link::kMaxOpenSectors);
  EXPECT_NEAR(m->open_sectors[link::kMaxOpenSectors - 1].begin_rad, s->bearing(2 * (link::kMaxOpenSectors - 1)) - 0.5 * deg, 1e-6);
}

}  // namespace
}  // namespace nbvscout::fit_link
