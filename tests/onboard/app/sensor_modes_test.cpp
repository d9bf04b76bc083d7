// SensorModes over the real Sick sensor server fed with synthetic scans:
// speed modes, streaming on/off, batches beyond the server's kMaxBatch in
// chunks, a single scan for a view, and the mode they all return to.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "onboard/app/sensor_modes.hpp"

namespace nbvscout::app {
namespace {

using sensor_server::Mode;
using sensor_server::SickSensorServer;

class SensorModesTest : public ::testing::Test {
 protected:
  SensorModesTest() : server_(std::make_unique<SickSensorServer>(sensor_server::ServerConfig{})), modes_(*server_) {}

  // One 181-beam scan of a wall 2 m ahead, at time t (s).
  void feed(double t, std::uint8_t averaged = 1) {
    sick::LmsScan s;
    s.scan.count = 181;
    s.scan.angle_min = static_cast<float>(-M_PI / 2);
    s.scan.angle_increment = static_cast<float>(M_PI / 180);
    for (std::size_t i = 0; i < s.scan.count; ++i) {
      const double b = s.scan.bearing(i);
      s.scan.range[i] = std::abs(b) < 1.2 ? static_cast<float>(2.0 / std::cos(b)) : std::nanf("");
    }
    s.scan.stamp_s = t;
    s.stamp_ns = static_cast<std::int64_t>(t * 1e9);
    s.header.averaged_scans = averaged;
    s.header.count = 181;
    server_->on_scan(s);
  }

  // Feeds scans at 75/s until the server's batch is complete; returns how many it took.
  std::size_t complete_batch() {
    std::size_t n = 0;
    while (!server_->batch_ready() && n < 100) feed(t_ += 1.0 / 75, 1), ++n;
    return n;
  }

  std::unique_ptr<SickSensorServer> server_;
  SensorModes modes_;
  double t_ = 10.0;
};

TEST_F(SensorModesTest, SpeedModesStreamAndContinuousOffSilences) {
  ASSERT_EQ(modes_.start({Mode::kContinuous, 0}), sensor_server::ServerStatus::kOk);
  EXPECT_TRUE(modes_.streaming());
  modes_.set_rate(5);
  EXPECT_EQ(server_->mode(), Mode::kRate);
  EXPECT_TRUE(modes_.streaming());
  modes_.set_rate(7);
  EXPECT_EQ(modes_.counters().refused, 1U);
  EXPECT_EQ(server_->mode(), Mode::kRate);
  modes_.set_continuous(false);
  EXPECT_FALSE(modes_.streaming());
  modes_.set_continuous(true);
  EXPECT_TRUE(modes_.streaming());
  EXPECT_EQ(server_->mode(), Mode::kContinuous);  // continuous on: every scan again
  modes_.set_averaging(4);
  EXPECT_EQ(server_->mode(), Mode::kMean);
  EXPECT_EQ(server_->wanted_output().mean_of, 4);
  modes_.set_averaging(1);
  EXPECT_EQ(server_->mode(), Mode::kContinuous);
  EXPECT_EQ(server_->wanted_output().mean_of, 0);
}

TEST_F(SensorModesTest, ABatchBeyondTheServersCapacityComesInChunksThenTheModeResumes) {
  ASSERT_EQ(modes_.start({Mode::kRate, 30}), sensor_server::ServerStatus::kOk);
  modes_.request_batch(20);
  EXPECT_TRUE(modes_.collecting());
  EXPECT_FALSE(modes_.streaming());
  EXPECT_EQ(server_->mode(), Mode::kBatch);
  EXPECT_EQ(complete_batch(), SickSensorServer::kMaxBatch);
  EXPECT_EQ(server_->batch().size(), SickSensorServer::kMaxBatch);
  modes_.batch_sent(server_->batch().size());
  EXPECT_TRUE(modes_.collecting());
  EXPECT_EQ(complete_batch(), 4U);
  modes_.batch_sent(server_->batch().size());
  EXPECT_FALSE(modes_.collecting());
  EXPECT_TRUE(modes_.streaming());
  EXPECT_EQ(server_->mode(), Mode::kRate);  // back to 30 scans/s
  modes_.request_batch(0);
  EXPECT_EQ(modes_.counters().refused, 1U);
}

TEST_F(SensorModesTest, ASingleScanForAViewCutsABatchAndResumes) {
  ASSERT_EQ(modes_.start({Mode::kContinuous, 0}), sensor_server::ServerStatus::kOk);
  modes_.set_continuous(false);
  modes_.request_batch(30);
  modes_.request_single_scan();
  EXPECT_EQ(modes_.counters().batches_cut, 1U);
  EXPECT_TRUE(modes_.single_pending());
  modes_.request_batch(3);  // refused while the view's scan is pending
  EXPECT_EQ(modes_.counters().refused, 1U);
  EXPECT_EQ(complete_batch(), 1U);
  modes_.batch_sent(1);
  EXPECT_FALSE(modes_.single_pending());
  EXPECT_FALSE(modes_.collecting());
  EXPECT_FALSE(modes_.streaming());  // continuous was off before the view
  EXPECT_EQ(server_->mode(), Mode::kContinuous);
}

}  // namespace
}  // namespace nbvscout::app
