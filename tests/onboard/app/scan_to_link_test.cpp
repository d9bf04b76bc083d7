// A served scan to the link's LocalModel and RawScan: every fitted polyline
// and vertex, the pose given, the scan's field of view and the configured
// sensing model; the largest fit of an LMS scan fits a LocalModel whole.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "onboard/app/scan_to_link.hpp"

namespace nbvscout::app {
namespace {

std::unique_ptr<sensor_server::ServedScan> served(std::size_t polylines, std::size_t vertices_each) {
  auto s = std::make_unique<sensor_server::ServedScan>();
  s->raw.scan.count = 361;
  s->raw.scan.angle_min = static_cast<float>(-M_PI / 2);
  s->raw.scan.angle_increment = static_cast<float>(M_PI / 360);
  for (std::size_t i = 0; i < 361; ++i) s->raw.scan.range[i] = 1.0F + 0.001F * static_cast<float>(i);
  s->raw.scan.range[10] = std::nanf("");
  s->raw.stamp_ns = 12'345'678'900;
  s->fitted = true;
  for (std::size_t p = 0; p < polylines; ++p) {
    const auto begin = static_cast<std::uint16_t>(s->fit.vertices.size());
    for (std::size_t v = 0; v < vertices_each; ++v) {
      if (!s->fit.vertices.push_back(core::Point2f{static_cast<float>(p), static_cast<float>(v) * 0.5F})) break;
    }
    const auto n = static_cast<std::uint16_t>(s->fit.vertices.size() - begin);
    (void)s->fit.polylines.push_back(fit::Polyline{0, 1, begin, n});
  }
  return s;
}

TEST(ScanToLink, CarriesEveryPolylineWithThePoseAndTheSensingModel) {
  const auto s = served(3, 4);
  auto m = std::make_unique<link::LocalModel>();
  m->apex_count = 5;  // stale content is cleared
  const SensingModel sensing{0.1, 8.0, 1.0};
  ASSERT_TRUE(to_local_model(*s, core::Pose2{1.0, -2.0, 0.5}, sensing, 3, *m));
  EXPECT_EQ(m->view_stop, 3);
  EXPECT_NEAR(m->stamp_s, 12.3456789, 1e-9);
  EXPECT_NEAR(m->odometry.x, 1.0, 1e-12);
  EXPECT_NEAR(m->odometry.theta, 0.5, 1e-12);
  EXPECT_NEAR(m->sensor.fov_rad, M_PI, 1e-5);
  EXPECT_NEAR(m->sensor.min_range_m, 0.1, 1e-12);
  EXPECT_NEAR(m->sensor.max_incidence_rad, 1.0, 1e-12);
  EXPECT_EQ(m->polyline_count, 3);
  EXPECT_EQ(m->vertex_count, 12);
  EXPECT_EQ(m->apex_count, 0);
  const auto second = m->polyline(1);
  ASSERT_EQ(second.size(), 4U);
  EXPECT_NEAR(second[3].x, 1.0, 1e-6);
  EXPECT_NEAR(second[3].y, 1.5, 1e-6);
}

TEST(ScanToLink, TheLargestFitOfAnLmsScanFits) {
  // At most 401 vertices and, at two or more each, 200 polylines: exactly
  // the LocalModel's capacity, so no fitted polyline is ever cut.
  const auto s = served(201, 2);
  ASSERT_EQ(s->fit.vertices.size(), core::kMaxBeams);
  auto m = std::make_unique<link::LocalModel>();
  EXPECT_TRUE(to_local_model(*s, {}, SensingModel{}, 0, *m));
  EXPECT_EQ(m->view_stop, 0);
  EXPECT_EQ(m->polyline_count, link::kMaxPolylines);
  EXPECT_EQ(m->vertex_count, 2 * link::kMaxPolylines);
  static_assert(link::kMaxVertices >= core::kMaxBeams && link::kMaxPolylines >= core::kMaxBeams / 2);
}

TEST(ScanToLink, RawScanKeepsTheBeamsAndTheirGeometry) {
  const auto s = served(0, 0);
  auto r = std::make_unique<link::RawScan>();
  to_raw_scan(*s, core::Pose2{0.0, 0.0, 1.0}, *r);
  EXPECT_EQ(r->count, 361);
  EXPECT_FLOAT_EQ(r->angle_min, s->raw.scan.angle_min);
  EXPECT_FLOAT_EQ(r->range[360], 1.36F);
  EXPECT_TRUE(std::isnan(r->range[10]));
  EXPECT_NEAR(r->odometry.theta, 1.0, 1e-12);
}

}  // namespace
}  // namespace nbvscout::app
