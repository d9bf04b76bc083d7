// The Sick sensor server's modes and fitting, fed hand-made scans.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <numbers>

#include "onboard/sensor_server/rate_decimator.hpp"
#include "onboard/sensor_server/sick_sensor_server.hpp"

namespace nbvscout::sensor_server {
namespace {

// A 361-beam scan of a wall 2 m in front (x = 2), stamped t.
sick::LmsScan wall_scan(double t, std::uint8_t averaged = 1) {
  sick::LmsScan s;
  s.scan.count = 361;
  s.scan.angle_min = static_cast<float>(-std::numbers::pi / 2);
  s.scan.angle_increment = static_cast<float>(std::numbers::pi / 360);
  for (std::size_t i = 0; i < 361; ++i) {
    const double b = s.scan.bearing(i);
    s.scan.range[i] = std::cos(b) > 0.3 ? static_cast<float>(2.0 / std::cos(b)) : std::nanf("");
  }
  s.scan.stamp_s = t;
  s.header.count = 361;
  s.header.averaged_scans = averaged;
  return s;
}

double served_rate(std::uint16_t rate, double input_hz, double seconds) {
  auto server = std::make_unique<SickSensorServer>(ServerConfig{});
  EXPECT_EQ(server->set_rate(rate), ServerStatus::kOk);
  std::uint64_t seen = 0;
  double first = -1.0;
  double last = 0.0;
  std::size_t n = 0;
  for (double t = 0.0; t < seconds; t += 1.0 / input_hz) {
    server->on_scan(wall_scan(t));
    if (const ServedScan* s = server->latest_after(seen)) {
      seen = s->sequence;
      if (first < 0) first = s->raw.scan.stamp_s;
      last = s->raw.scan.stamp_s;
      ++n;
    }
  }
  return static_cast<double>(n - 1) / (last - first);
}

TEST(RateDecimator, KeepsTheAskedRateFromAFasterStream) {
  RateDecimator d;
  d.configure(30.0, 0.0);
  int taken = 0;
  for (int i = 0; i < 375; ++i) taken += d.take(i / 37.5) ? 1 : 0;  // 10 s at 37.5 Hz
  EXPECT_NEAR(taken, 300, 1);
  d.configure(5.0, 0.0);
  EXPECT_TRUE(d.take(0.0));
  EXPECT_FALSE(d.take(0.1));
  EXPECT_TRUE(d.take(0.2));
  EXPECT_TRUE(d.take(5.0));  // after a stall: no burst to catch up
  EXPECT_FALSE(d.take(5.1));
}

TEST(SickSensorServer, SpeedModesDeliverTheirRates) {
  EXPECT_NEAR(served_rate(30, 37.5, 10.0), 30.0, 0.3);
  EXPECT_NEAR(served_rate(5, 37.5, 10.0), 5.0, 0.05);
  EXPECT_NEAR(served_rate(1, 75.0, 10.0), 1.0, 0.01);
}

TEST(SickSensorServer, RejectsModesItDoesNotHave) {
  auto server = std::make_unique<SickSensorServer>(ServerConfig{});
  EXPECT_EQ(server->set_rate(10), ServerStatus::kBadRate);
  EXPECT_EQ(server->request_batch(0), ServerStatus::kBadBatch);
  EXPECT_EQ(server->request_batch(SickSensorServer::kMaxBatch + 1), ServerStatus::kBadBatch);
  EXPECT_EQ(server->set_mean(1), ServerStatus::kBadMean);
  ServerConfig bad;
  bad.fit.epsilon_m = -1.0;
  EXPECT_EQ(SickSensorServer(bad).configure_status(), ServerStatus::kBadFitParams);
}

TEST(SickSensorServer, ContinuousFitsEveryScanWithinTheBound) {
  auto server = std::make_unique<SickSensorServer>(ServerConfig{});
  server->on_scan(wall_scan(0.0));
  const ServedScan* s = server->latest_after(0);
  ASSERT_NE(s, nullptr);
  ASSERT_TRUE(s->fitted);
  ASSERT_EQ(s->fit.polylines.size(), 1U);
  for (const auto& v : s->fit.vertices_of(s->fit.polylines[0])) EXPECT_NEAR(v.x, 2.0, 0.025);
  EXPECT_GE(s->ready_ns, s->raw.stamp_ns);
  EXPECT_EQ(server->latest_after(s->sequence), nullptr);
  server->on_scan(wall_scan(0.1));
  EXPECT_EQ(server->latest_after(1)->sequence, 2U);
}

TEST(SickSensorServer, BatchHandsOutTheNextNScansTogether) {
  auto server = std::make_unique<SickSensorServer>(ServerConfig{});
  ASSERT_EQ(server->request_batch(4), ServerStatus::kOk);
  for (int i = 0; i < 3; ++i) server->on_scan(wall_scan(i * 0.02));
  EXPECT_FALSE(server->batch_ready());
  EXPECT_TRUE(server->batch().empty());
  server->on_scan(wall_scan(0.06));
  server->on_scan(wall_scan(0.08));  // beyond the batch: skipped
  ASSERT_TRUE(server->batch_ready());
  const auto batch = server->batch();
  ASSERT_EQ(batch.size(), 4U);
  for (std::size_t i = 0; i < 4; ++i) EXPECT_NEAR(batch[i].raw.scan.stamp_s, 0.02 * static_cast<double>(i), 1e-12);
  EXPECT_EQ(server->counters().skipped, 1U);
  EXPECT_EQ(server->latest_after(0), nullptr);
}

TEST(SickSensorServer, MeanModeAsksTheSensorAndServesOnlyItsMeans) {
  auto server = std::make_unique<SickSensorServer>(ServerConfig{});
  ASSERT_EQ(server->set_mean(5), ServerStatus::kOk);
  EXPECT_EQ(server->wanted_output().mean_of, 5);
  server->on_scan(wall_scan(0.0, 1));  // the sensor has not switched yet
  EXPECT_EQ(server->latest_after(0), nullptr);
  server->on_scan(wall_scan(0.1, 5));
  ASSERT_NE(server->latest_after(0), nullptr);
  EXPECT_EQ(server->latest_after(0)->raw.header.averaged_scans, 5);
  ASSERT_EQ(server->set_continuous(), ServerStatus::kOk);
  EXPECT_EQ(server->wanted_output().mean_of, 0);
}

}  // namespace
}  // namespace nbvscout::sensor_server
