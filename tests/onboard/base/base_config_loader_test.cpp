// The YAML loader on the shipped config/base.yaml and on broken inputs.
#include "onboard/base/base_config_loader.hpp"

#include <gtest/gtest.h>

namespace nbvscout::base {
namespace {

TEST(BaseConfigLoader, ShippedConfigLoadsAndValidates) {
  LoadedBaseConfig c;
  const std::string e = load_base_config(std::string(NBVSCOUT_SOURCE_DIR) + "/config/base.yaml", c);
  ASSERT_EQ(e, "");
  EXPECT_EQ(c.can.backend, "socketcan");
  EXPECT_EQ(c.base.left.node_id, 1);
  EXPECT_TRUE(c.base.right.inverted);
  EXPECT_DOUBLE_EQ(c.base.heartbeat_period_s, 0.015);
  EXPECT_DOUBLE_EQ(c.base.command_timeout_s, 0.5);
  EXPECT_DOUBLE_EQ(c.base.counts_per_rev, 4096.0);
}

TEST(BaseConfigLoader, ErrorsNameTheProblem) {
  const auto parse = [](const std::string& text) {
    LoadedBaseConfig c;
    return parse_base_config(text, c);
  };
  EXPECT_EQ(parse("kinematics: {wheel_radius: 0.1}"), "kinematics.wheel_radius: unknown key");
  EXPECT_EQ(parse("drives: {left: {node_id: 2}}"),
            "drives.*.node_id and drives.master_node_id must be distinct CANopen node ids 1..127; "
            "got left 2, right 2, master 127");
  EXPECT_EQ(parse("kinematics: {wheel_radius_m: 5}"),
            "kinematics.wheel_radius_m must be in (0, 2) m and track_width_m in (0, 5) m; "
            "got wheel_radius_m 5, track_width_m 0.4");
  EXPECT_EQ(parse("can: {backend: uart}"), "can.backend: must be one of socketcan or virtual, got 'uart'");
  EXPECT_EQ(parse("control: {command_timeout_s: -1}").substr(0, 8), "control.");
  EXPECT_EQ(parse("limits: {max_linear_speed_mps: fast}"),
            "limits.max_linear_speed_mps: expected a number, got 'fast'");
  EXPECT_EQ(parse("drives: {left: {node_id: 300}}"), "drives.left.node_id: must be in [0, 255], got 300");
  EXPECT_NE(parse("limits: [1, 2").find("base config:"), std::string::npos);
  LoadedBaseConfig c;
  EXPECT_NE(load_base_config("/nonexistent.yaml", c).find("cannot read"), std::string::npos);
}

}  // namespace
}  // namespace nbvscout::base
