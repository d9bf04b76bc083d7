// config/sick.yaml and its loader.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "onboard/sensor_server/sick_config.hpp"

namespace nbvscout::sensor_server {
namespace {

TEST(SickConfig, LoadsTheShippedFile) {
  std::string error;
  const auto c = load_sick_config(std::string(NBVSCOUT_SOURCE_DIR) + "/config/sick.yaml", error);
  ASSERT_TRUE(c) << error;
  EXPECT_FALSE(c->driver.device.empty());
  EXPECT_EQ(c->driver.session.target_baud, 500000U);
  EXPECT_EQ(c->driver.session.probe_bauds[0], 9600U);
  EXPECT_EQ(c->driver.session.resolution_cdeg, 50);
  EXPECT_EQ(c->driver.session.max_retries, 2);
  EXPECT_NEAR(c->server.fit.epsilon_m, 0.025, 1e-12);
  EXPECT_EQ(c->start.mode, Mode::kContinuous);
}

TEST(SickConfig, ReportsBadValuesAsText) {
  const auto path = std::filesystem::temp_directory_path() / ("nbv-sick-" + std::to_string(::getpid()) + ".yaml");
  std::string error;
  {
    std::ofstream(path) << "sick:\n  device: /tmp/x\n  baud: 115200\n";
  }
  EXPECT_FALSE(load_sick_config(path.string(), error));
  EXPECT_NE(error.find("baud"), std::string::npos) << error;
  {
    std::ofstream(path) << "sick:\n  baud: 500000\n";
  }
  EXPECT_FALSE(load_sick_config(path.string(), error));
  EXPECT_NE(error.find("device"), std::string::npos) << error;
  {
    std::ofstream(path) << "sick: [unclosed\n";
  }
  EXPECT_FALSE(load_sick_config(path.string(), error));
  {
    std::ofstream(path) << "sick:\n  device: /tmp/x\nserver:\n  mode: rate:x\n";
  }
  EXPECT_FALSE(load_sick_config(path.string(), error));
  EXPECT_NE(error.find("mode"), std::string::npos) << error;
  std::filesystem::remove(path);
  EXPECT_FALSE(load_sick_config("/nonexistent.yaml", error));
}

TEST(SickConfig, ParsesModes) {
  EXPECT_EQ(parse_mode("rate:30")->value, 30);
  EXPECT_EQ(parse_mode("batch:8")->mode, Mode::kBatch);
  EXPECT_EQ(parse_mode("mean:5")->mode, Mode::kMean);
  EXPECT_FALSE(parse_mode("fast"));
  EXPECT_FALSE(parse_mode("rate:"));
}

}  // namespace
}  // namespace nbvscout::sensor_server
