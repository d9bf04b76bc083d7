// config/world.yaml: the shipped file loads and validates; a missing key or
// a value out of range is an error naming it.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <numbers>
#include <string>

#include <unistd.h>

#include "sim/world/world_config.hpp"

#include "yaml_config/compose.hpp"

namespace nbvscout::world {
namespace {

namespace fs = std::filesystem;
const fs::path kConfig = fs::path(NBVSCOUT_SOURCE_DIR) / "config/world.yaml";

// The file with its includes (config/sensing.yaml, robot_geometry.yaml)
// expanded, so an edit can reach every key.
std::string read(const fs::path& p) {
  std::string error;
  const std::optional<YAML::Node> n = yaml_config::load_composed(p, error);
  EXPECT_TRUE(n) << error;
  return n ? yaml_config::emit(*n) + "\n" : std::string();
}

TEST(WorldConfig, ShippedFileLoads) {
  std::string error;
  const auto c = load_world_config(kConfig, error);
  ASSERT_TRUE(c) << error;
  EXPECT_NEAR(c->laser.field_of_view_rad, std::numbers::pi, 1e-12);
  EXPECT_NEAR(c->laser.incidence_limit_rad, 60.0 * std::numbers::pi / 180.0, 1e-12);  // config/sensing.yaml
  EXPECT_GT(c->laser.max_range_m, 0.0);
  EXPECT_EQ(validate(c->laser), LaserParamError::kOk);
  EXPECT_GT(c->robot_radius_m, 0.0);
  EXPECT_GT(c->map.index_cell_m, 0.0);
}

class EditedConfig : public ::testing::Test {
 protected:
  void TearDown() override { fs::remove(path_); }
  std::optional<WorldConfig> load_with(const std::string& from, const std::string& to) {
    std::string text = read(kConfig);
    const auto at = text.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    if (at != std::string::npos) text.replace(at, from.size(), to);
    std::ofstream(path_) << text;
    return load_world_config(path_, error_);
  }
  fs::path path_ = fs::temp_directory_path() / ("nbvscout-world-config-" + std::to_string(::getpid()) + ".yaml");
  std::string error_;
};

TEST_F(EditedConfig, MissingKeysAndBadValuesAreNamed) {
  EXPECT_FALSE(load_with("max_range_m: 8.0", "max_range: 8.0"));
  // The misspelt key is named (the field table knows every key), before the one it leaves missing.
  EXPECT_EQ(error_, path_.string() + ": laser.max_range: unknown key");  // FILE: section.key: what is wrong
  EXPECT_FALSE(load_with("max_range_m: 8.0", "max_range_m: -1"));
  EXPECT_NE(error_.find("max_range_m"), std::string::npos) << error_;
  EXPECT_FALSE(load_with("radius_m: 0.25", "radius_m: fat"));
  EXPECT_NE(error_.find("robot.radius_m"), std::string::npos) << error_;
  EXPECT_FALSE(load_with("    yaw_rad: 0.0", "    yaw: 0.0"));
  EXPECT_NE(error_.find("robot.sensor_mount.yaw: unknown key"), std::string::npos) << error_;
  EXPECT_FALSE(load_with("grazing_dropout_probability: 1.0", "grazing_dropout_probability: 2.0"));
  EXPECT_NE(error_.find("grazing_dropout_probability"), std::string::npos) << error_;
  EXPECT_FALSE(load_with("index_cell_m: 0.5", "index_cell_m: 0"));
  EXPECT_NE(error_.find("index_cell_m"), std::string::npos) << error_;
  EXPECT_FALSE(load_with("laser:", "laser: [1"));
  EXPECT_FALSE(load_world_config("/nonexistent/world.yaml", error_));
}

}  // namespace
}  // namespace nbvscout::world
