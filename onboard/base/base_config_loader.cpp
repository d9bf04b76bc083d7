#include "onboard/base/base_config_loader.hpp"

#include <yaml-cpp/yaml.h>

#include <cstdint>
#include <fstream>
#include <initializer_list>
#include <sstream>
#include <string_view>

namespace nbvscout::base {

namespace {

// Rejects keys that the schema does not know (a typo must not silently
// leave a default in place).
std::string check_keys(const YAML::Node& node, const std::string& where,
                       std::initializer_list<std::string_view> known) {
  if (!node || node.IsNull()) return {};
  if (!node.IsMap()) return where + " must be a mapping";
  for (const auto& kv : node) {
    const auto key = kv.first.as<std::string>();
    bool ok = false;
    for (const std::string_view k : known) ok = ok || key == k;
    if (!ok) return "unknown key " + where + "." + key;
  }
  return {};
}

template <typename T>
void read(const YAML::Node& node, const char* key, T& value) {
  if (node && node[key]) value = node[key].as<T>();
}

void read_u8(const YAML::Node& node, const char* key, std::uint8_t& value) {
  if (node && node[key]) value = static_cast<std::uint8_t>(node[key].as<unsigned>());
}

std::string parse(const YAML::Node& root, LoadedBaseConfig& out) {
  if (std::string e = check_keys(root, "base", {"can", "drives", "kinematics", "limits", "control", "follower"});
      !e.empty()) {
    return e;
  }
  BaseConfig& c = out.base;
  const YAML::Node can = root["can"];
  if (std::string e = check_keys(can, "can", {"backend", "interface"}); !e.empty()) return e;
  read(can, "backend", out.can.backend);
  read(can, "interface", out.can.interface);
  if (out.can.backend != "socketcan" && out.can.backend != "virtual") {
    return "can.backend must be socketcan or virtual";
  }

  const YAML::Node drives = root["drives"];
  if (std::string e = check_keys(drives, "drives",
                                 {"left", "right", "master_node_id", "master_heartbeat_timeout_s", "heartbeat_period_s", "heartbeat_loss_periods", "sdo_timeout_s",
                                  "sdo_retries", "boot_timeout_s", "boot_retries", "quick_stop_decel_mps2",
                                  "profile_accel_mps2"});
      !e.empty()) {
    return e;
  }
  for (const char* side : {"left", "right"}) {
    const YAML::Node d = drives ? drives[side] : YAML::Node{};
    if (std::string e = check_keys(d, std::string("drives.") + side, {"node_id", "inverted"}); !e.empty()) return e;
    DriveConfig& dc = std::string_view(side) == "left" ? c.left : c.right;
    read_u8(d, "node_id", dc.node_id);
    read(d, "inverted", dc.inverted);
  }
  read_u8(drives, "master_node_id", c.master_node_id);
  read(drives, "master_heartbeat_timeout_s", c.master_heartbeat_timeout_s);
  read(drives, "heartbeat_period_s", c.heartbeat_period_s);
  read(drives, "heartbeat_loss_periods", c.heartbeat_loss_periods);
  read(drives, "sdo_timeout_s", c.sdo_timeout_s);
  read(drives, "sdo_retries", c.sdo_retries);
  read(drives, "boot_timeout_s", c.boot_timeout_s);
  read(drives, "boot_retries", c.boot_retries);
  read(drives, "quick_stop_decel_mps2", c.quick_stop_decel_mps2);
  read(drives, "profile_accel_mps2", c.profile_accel_mps2);

  const YAML::Node kin = root["kinematics"];
  if (std::string e = check_keys(kin, "kinematics",
                                 {"wheel_radius_m", "track_width_m", "encoder_counts_per_rev", "gear_ratio"});
      !e.empty()) {
    return e;
  }
  read(kin, "wheel_radius_m", c.wheel_radius_m);
  read(kin, "track_width_m", c.track_width_m);
  read(kin, "encoder_counts_per_rev", c.counts_per_rev);
  read(kin, "gear_ratio", c.gear_ratio);

  const YAML::Node lim = root["limits"];
  if (std::string e = check_keys(lim, "limits",
                                 {"max_linear_speed_mps", "max_angular_speed_radps", "max_linear_accel_mps2",
                                  "max_angular_accel_radps2", "max_wheel_speed_mps"});
      !e.empty()) {
    return e;
  }
  read(lim, "max_linear_speed_mps", c.max_linear_speed_mps);
  read(lim, "max_angular_speed_radps", c.max_angular_speed_radps);
  read(lim, "max_linear_accel_mps2", c.max_linear_accel_mps2);
  read(lim, "max_angular_accel_radps2", c.max_angular_accel_radps2);
  read(lim, "max_wheel_speed_mps", c.max_wheel_speed_mps);

  const YAML::Node ctl = root["control"];
  if (std::string e = check_keys(ctl, "control", {"loop_rate_hz", "command_timeout_s", "nodata_periods"});
      !e.empty()) {
    return e;
  }
  read(ctl, "loop_rate_hz", c.loop_rate_hz);
  read(ctl, "command_timeout_s", c.command_timeout_s);
  read(ctl, "nodata_periods", c.nodata_periods);

  const YAML::Node fol = root["follower"];
  if (std::string e = check_keys(fol, "follower",
                                 {"cruise_speed_mps", "rotate_speed_radps", "position_tolerance_m",
                                  "heading_tolerance_rad", "heading_gain_per_s", "cross_track_gain_per_m2",
                                  "realign_threshold_rad"});
      !e.empty()) {
    return e;
  }
  FollowerConfig& f = c.follower;
  read(fol, "cruise_speed_mps", f.cruise_speed_mps);
  read(fol, "rotate_speed_radps", f.rotate_speed_radps);
  read(fol, "position_tolerance_m", f.position_tolerance_m);
  read(fol, "heading_tolerance_rad", f.heading_tolerance_rad);
  read(fol, "heading_gain_per_s", f.heading_gain_per_s);
  read(fol, "cross_track_gain_per_m2", f.cross_track_gain_per_m2);
  read(fol, "realign_threshold_rad", f.realign_threshold_rad);

  const ConfigError err = validate(c);
  if (err != ConfigError::kOk) return std::string(describe(err));
  return {};
}

}  // namespace

std::string parse_base_config(const std::string& yaml_text, LoadedBaseConfig& out) {
  try {
    return parse(YAML::Load(yaml_text), out);
  } catch (const YAML::Exception& e) {
    return std::string("base config: ") + e.what();
  }
}

std::string load_base_config(const std::string& path, LoadedBaseConfig& out) {
  std::ifstream in(path);
  if (!in) return "cannot read " + path;
  std::stringstream text;
  text << in.rdbuf();
  std::string e = parse_base_config(text.str(), out);
  return e.empty() ? e : path + ": " + e;
}

}  // namespace nbvscout::base
