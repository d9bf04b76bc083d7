#include "onboard/base/base_config_loader.hpp"

#include <yaml-cpp/yaml.h>

#include <cstdint>
#include <fstream>
#include <initializer_list>
#include <sstream>
#include <string_view>
#include <type_traits>

#include "yaml_config/compose.hpp"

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
    if (!ok) return where + "." + key + ": unknown key";
  }
  return {};
}

// A value of the wrong type, reported with its key (yaml-cpp's own message
// names only the line).
struct KeyError : YAML::Exception {
  using YAML::Exception::Exception;
};

template <typename T>
void read(const YAML::Node& node, const std::string& where, const char* key, T& value) {
  if (!node || !node[key]) return;
  const YAML::Node v = node[key];
  try {
    value = v.as<T>();
  } catch (const YAML::Exception&) {
    const char* kind = std::is_same_v<T, bool> ? "true or false"
                       : std::is_same_v<T, std::string> ? "text"
                       : std::is_integral_v<T>          ? "a whole number"
                                                        : "a number";
    throw KeyError(v.Mark(), where + "." + key + ": expected " + kind + ", got '" +
                                        (v.IsScalar() ? v.Scalar() : std::string("a list or map")) + "'");
  }
}

void read_u8(const YAML::Node& node, const std::string& where, const char* key, std::uint8_t& value) {
  unsigned wide = value;
  read(node, where, key, wide);
  if (wide > 255) throw KeyError(node[key].Mark(), where + "." + key + ": must be 0..255, got " + std::to_string(wide));
  value = static_cast<std::uint8_t>(wide);
}

using yaml_config::text_of;

// The values validate() found wrong, for the message.
std::string values_of(ConfigError e, const BaseConfig& c) {
  switch (e) {
    case ConfigError::kNodeIds:
      return "left " + std::to_string(c.left.node_id) + ", right " + std::to_string(c.right.node_id) + ", master " +
             std::to_string(c.master_node_id);
    case ConfigError::kHeartbeat:
      return "heartbeat_period_s " + text_of(c.heartbeat_period_s) + ", heartbeat_loss_periods " +
             std::to_string(c.heartbeat_loss_periods) + ", master_heartbeat_timeout_s " +
             text_of(c.master_heartbeat_timeout_s);
    case ConfigError::kSdo:
      return text_of(c.sdo_timeout_s);
    case ConfigError::kBoot:
      return text_of(c.boot_timeout_s);
    case ConfigError::kGeometry:
      return "wheel_radius_m " + text_of(c.wheel_radius_m) + ", track_width_m " + text_of(c.track_width_m);
    case ConfigError::kEncoder:
      return "encoder_counts_per_rev " + text_of(c.counts_per_rev) + ", gear_ratio " + text_of(c.gear_ratio);
    case ConfigError::kLimits:
      return "max_linear_speed_mps " + text_of(c.max_linear_speed_mps) + ", max_angular_speed_radps " +
             text_of(c.max_angular_speed_radps) + ", max_linear_accel_mps2 " + text_of(c.max_linear_accel_mps2) +
             ", max_angular_accel_radps2 " + text_of(c.max_angular_accel_radps2) + ", max_wheel_speed_mps " +
             text_of(c.max_wheel_speed_mps) + ", drives.quick_stop_decel_mps2 " + text_of(c.quick_stop_decel_mps2) +
             ", drives.profile_accel_mps2 " + text_of(c.profile_accel_mps2);
    case ConfigError::kLoop:
      return "loop_rate_hz " + text_of(c.loop_rate_hz) + ", command_timeout_s " + text_of(c.command_timeout_s) +
             ", nodata_periods " + std::to_string(c.nodata_periods);
    case ConfigError::kFollower: {
      const FollowerConfig& f = c.follower;
      return "cruise_speed_mps " + text_of(f.cruise_speed_mps) + ", rotate_speed_radps " +
             text_of(f.rotate_speed_radps) + ", position_tolerance_m " + text_of(f.position_tolerance_m) +
             ", heading_tolerance_rad " + text_of(f.heading_tolerance_rad) + ", heading_gain_per_s " +
             text_of(f.heading_gain_per_s) + ", cross_track_gain_per_m2 " + text_of(f.cross_track_gain_per_m2) +
             ", realign_threshold_rad " + text_of(f.realign_threshold_rad);
    }
    case ConfigError::kOk:
      break;
  }
  return {};
}

std::string parse(const YAML::Node& root, LoadedBaseConfig& out) {
  if (std::string e = check_keys(root, "base", {"can", "drives", "kinematics", "limits", "control", "follower"});
      !e.empty()) {
    return e;
  }
  BaseConfig& c = out.base;
  const YAML::Node can = root["can"];
  if (std::string e = check_keys(can, "can", {"backend", "interface"}); !e.empty()) return e;
  read(can, "can", "backend", out.can.backend);
  read(can, "can", "interface", out.can.interface);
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
    read_u8(d, std::string("drives.") + side, "node_id", dc.node_id);
    read(d, std::string("drives.") + side, "inverted", dc.inverted);
  }
  read_u8(drives, "drives", "master_node_id", c.master_node_id);
  read(drives, "drives", "master_heartbeat_timeout_s", c.master_heartbeat_timeout_s);
  read(drives, "drives", "heartbeat_period_s", c.heartbeat_period_s);
  read(drives, "drives", "heartbeat_loss_periods", c.heartbeat_loss_periods);
  read(drives, "drives", "sdo_timeout_s", c.sdo_timeout_s);
  read(drives, "drives", "sdo_retries", c.sdo_retries);
  read(drives, "drives", "boot_timeout_s", c.boot_timeout_s);
  read(drives, "drives", "boot_retries", c.boot_retries);
  read(drives, "drives", "quick_stop_decel_mps2", c.quick_stop_decel_mps2);
  read(drives, "drives", "profile_accel_mps2", c.profile_accel_mps2);

  const YAML::Node kin = root["kinematics"];
  if (std::string e = check_keys(kin, "kinematics",
                                 {"wheel_radius_m", "track_width_m", "encoder_counts_per_rev", "gear_ratio"});
      !e.empty()) {
    return e;
  }
  read(kin, "kinematics", "wheel_radius_m", c.wheel_radius_m);
  read(kin, "kinematics", "track_width_m", c.track_width_m);
  read(kin, "kinematics", "encoder_counts_per_rev", c.counts_per_rev);
  read(kin, "kinematics", "gear_ratio", c.gear_ratio);

  const YAML::Node lim = root["limits"];
  if (std::string e = check_keys(lim, "limits",
                                 {"max_linear_speed_mps", "max_angular_speed_radps", "max_linear_accel_mps2",
                                  "max_angular_accel_radps2", "max_wheel_speed_mps"});
      !e.empty()) {
    return e;
  }
  read(lim, "limits", "max_linear_speed_mps", c.max_linear_speed_mps);
  read(lim, "limits", "max_angular_speed_radps", c.max_angular_speed_radps);
  read(lim, "limits", "max_linear_accel_mps2", c.max_linear_accel_mps2);
  read(lim, "limits", "max_angular_accel_radps2", c.max_angular_accel_radps2);
  read(lim, "limits", "max_wheel_speed_mps", c.max_wheel_speed_mps);

  const YAML::Node ctl = root["control"];
  if (std::string e = check_keys(ctl, "control", {"loop_rate_hz", "command_timeout_s", "nodata_periods"});
      !e.empty()) {
    return e;
  }
  read(ctl, "control", "loop_rate_hz", c.loop_rate_hz);
  read(ctl, "control", "command_timeout_s", c.command_timeout_s);
  read(ctl, "control", "nodata_periods", c.nodata_periods);

  const YAML::Node fol = root["follower"];
  if (std::string e = check_keys(fol, "follower",
                                 {"cruise_speed_mps", "rotate_speed_radps", "position_tolerance_m",
                                  "heading_tolerance_rad", "heading_gain_per_s", "cross_track_gain_per_m2",
                                  "realign_threshold_rad"});
      !e.empty()) {
    return e;
  }
  FollowerConfig& f = c.follower;
  read(fol, "follower", "cruise_speed_mps", f.cruise_speed_mps);
  read(fol, "follower", "rotate_speed_radps", f.rotate_speed_radps);
  read(fol, "follower", "position_tolerance_m", f.position_tolerance_m);
  read(fol, "follower", "heading_tolerance_rad", f.heading_tolerance_rad);
  read(fol, "follower", "heading_gain_per_s", f.heading_gain_per_s);
  read(fol, "follower", "cross_track_gain_per_m2", f.cross_track_gain_per_m2);
  read(fol, "follower", "realign_threshold_rad", f.realign_threshold_rad);

  const ConfigError err = validate(c);
  if (err != ConfigError::kOk) return std::string(describe(err)) + "; got " + values_of(err, c);
  return {};
}

}  // namespace

std::string parse_base_config(const std::string& yaml_text, LoadedBaseConfig& out) {
  try {
    return parse(YAML::Load(yaml_text), out);
  } catch (const KeyError& e) {
    return e.msg + " (line " + std::to_string(e.mark.line + 1) + ")";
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
