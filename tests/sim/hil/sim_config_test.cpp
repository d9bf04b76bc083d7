// config/sim.yaml: the shipped file loads, describes the robot config/base.yaml
// expects, and a missing or bad key is an error naming it.
#include "sim/hil/sim_config.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "onboard/base/base_config_loader.hpp"

#include "yaml_config/compose.hpp"

namespace nbvscout::hil {
namespace {

namespace fs = std::filesystem;

const fs::path kShipped = fs::path(NBVSCOUT_SOURCE_DIR) / "config/sim.yaml";

// The shipped file with its includes (world.yaml, base.yaml, ...) expanded,
// so an edit can reach every key.
std::string shipped_text() {
  std::string error;
  const std::optional<YAML::Node> n = yaml_config::load_composed(kShipped, error);
  EXPECT_TRUE(n) << error;
  return n ? yaml_config::emit(*n) + "\n" : std::string();
}

// Writes `text` as a config next to a copy of the shipped onboard files' names.
fs::path write(const std::string& text) {
  const fs::path p = fs::temp_directory_path() / ("nbv-sim-config-" + std::to_string(::getpid()) + ".yaml");
  std::ofstream(p) << text;
  return p;
}

std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

TEST(SimConfig, TheShippedFileLoadsAndMatchesTheBaseConfig) {
  std::string error;
  const auto c = load_sim_config(kShipped, error);
  ASSERT_TRUE(c) << error;
  EXPECT_NEAR(c->world.laser.max_range_m, 8.0, 1e-12);
  EXPECT_NEAR(c->world.robot_radius_m, 0.25, 1e-12);
  EXPECT_NEAR(c->report_period_s, 0.1, 1e-12);
  EXPECT_EQ(c->lms_power_on_baud, 9600U);
  EXPECT_EQ(c->sick_config, kShipped.parent_path() / "sick.yaml");
  base::LoadedBaseConfig b;
  ASSERT_EQ(base::load_base_config(c->base_config.string(), b), "");
  EXPECT_EQ(c->robot.left.node_id, b.base.left.node_id);
  EXPECT_EQ(c->robot.right.node_id, b.base.right.node_id);
  EXPECT_EQ(c->robot.left.inverted, b.base.left.inverted);
  EXPECT_EQ(c->robot.right.inverted, b.base.right.inverted);
  EXPECT_DOUBLE_EQ(c->robot.wheel_radius_m, b.base.wheel_radius_m);
  EXPECT_DOUBLE_EQ(c->robot.track_width_m, b.base.track_width_m);
  EXPECT_DOUBLE_EQ(c->robot.counts_per_rev, b.base.counts_per_rev);
  EXPECT_DOUBLE_EQ(c->robot.gear_ratio, b.base.gear_ratio);
  EXPECT_NE(c->robot.master_node_id, c->robot.left.node_id);
  EXPECT_NE(c->robot.master_node_id, c->robot.right.node_id);
}

TEST(SimConfig, AMissingKeyIsNamed) {
  std::string error;
  const fs::path p = write(replaced(shipped_text(), "  track_width_m: 0.4\n", ""));
  EXPECT_FALSE(load_sim_config(p, error));
  EXPECT_NE(error.find("kinematics.track_width_m"), std::string::npos) << error;
  const fs::path q = write(replaced(shipped_text(), "  report_s: 0.1", "  report: 0.1"));
  EXPECT_FALSE(load_sim_config(q, error));
  EXPECT_NE(error.find("periods.report: unknown key"), std::string::npos) << error;  // the misspelt key is named
  const fs::path r = write(replaced(shipped_text(), "  max_range_m: 8.0", ""));
  EXPECT_FALSE(load_sim_config(r, error));
  EXPECT_NE(error.find("laser.max_range_m"), std::string::npos) << error;
  fs::remove(p);
}

TEST(SimConfig, BadValuesAreRefusedWithTheirRule) {
  std::string error;
  const std::string text = shipped_text();
  struct Case {
    const char* from;
    const char* to;
    const char* says;
  };
  for (const Case& k :
       {Case{"    node_id: 2", "    node_id: 1", "node_id"}, Case{"  slip_left: 0.0", "  slip_left: 1.5", "slip_left"},
        Case{"  power_on_baud: 9600", "  power_on_baud: 19200", "power_on_baud"},
        Case{"  drive_step_s: 0.001", "  drive_step_s: 0.5", "drive_step_s"},
        Case{"  wheel_radius_m: 0.1", "  wheel_radius_m: -0.1", "wheel_radius_m"},
        Case{"  replug_after_s: 0.3", "  replug_after_s: fast", "replug_after_s"}}) {
    const fs::path p = write(replaced(text, k.from, k.to));
    EXPECT_FALSE(load_sim_config(p, error)) << k.to;
    EXPECT_NE(error.find(k.says), std::string::npos) << k.to << ": " << error;
    fs::remove(p);
  }
  EXPECT_FALSE(load_sim_config("/nonexistent/sim.yaml", error));
  EXPECT_FALSE(error.empty());
}

}  // namespace
}  // namespace nbvscout::hil
