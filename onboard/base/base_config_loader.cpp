#include "onboard/base/base_config_loader.hpp"

#include <yaml-cpp/yaml.h>

#include <array>
#include <fstream>
#include <sstream>

#include "yaml_config/field_table.hpp"

namespace nbvscout::base {

namespace {

using yaml_config::field;
using C = LoadedBaseConfig;
using B = BaseConfig;
using D = DriveConfig;
using F = FollowerConfig;

constexpr yaml_config::Range kAny{};
constexpr yaml_config::Range kByte{0, 255};
constexpr std::array<yaml_config::Choice, 2> kBackends{{{"socketcan", 0}, {"virtual", 1}}};

// base.yaml; every key optional (BaseConfig's initialisers are the
// defaults); the ranges across keys are validate()'s, checked after the read.
constexpr std::array<yaml_config::Field<C>, 35> kFields{
    field<&C::can, &CanBusSelection::backend>("can.backend", "", kAny, "socketcan (Linux CAN_RAW) or virtual",
                                               kBackends),
    field<&C::can, &CanBusSelection::interface>("can.interface", "", kAny, "SocketCAN interface or virtual bus name"),
    field<&C::base, &B::left, &D::node_id>("drives.left.node_id", "", kByte, "CANopen node id"),
    field<&C::base, &B::left, &D::inverted>("drives.left.inverted", "", kAny, "positive rotation drives backward"),
    field<&C::base, &B::right, &D::node_id>("drives.right.node_id", "", kByte, "CANopen node id"),
    field<&C::base, &B::right, &D::inverted>("drives.right.inverted", "", kAny, "positive rotation drives backward"),
    field<&C::base, &B::master_node_id>("drives.master_node_id", "", kByte, "the controller's own heartbeat id"),
    field<&C::base, &B::master_heartbeat_timeout_s>("drives.master_heartbeat_timeout_s", "s", kAny,
                                                    "drives stop when it is missing this long; 0: off"),
    field<&C::base, &B::heartbeat_period_s>("drives.heartbeat_period_s", "s", kAny, "drives' heartbeat (0x1017)"),
    field<&C::base, &B::heartbeat_loss_periods>("drives.heartbeat_loss_periods", "", kAny,
                                                "missing periods before a quick stop"),
    field<&C::base, &B::sdo_timeout_s>("drives.sdo_timeout_s", "s", kAny, "SDO reply deadline"),
    field<&C::base, &B::sdo_retries>("drives.sdo_retries", "", kAny, "SDO attempts after the first"),
    field<&C::base, &B::boot_timeout_s>("drives.boot_timeout_s", "s", kAny, "wait for boot-up / operational"),
    field<&C::base, &B::boot_retries>("drives.boot_retries", "", kAny, "NMT attempts after the first"),
    field<&C::base, &B::quick_stop_decel_mps2>("drives.quick_stop_decel_mps2", "m/s^2", kAny,
                                               "quick stop deceleration (0x6085)"),
    field<&C::base, &B::profile_accel_mps2>("drives.profile_accel_mps2", "m/s^2", kAny, "drives' own ramp"),
    field<&C::base, &B::wheel_radius_m>("kinematics.wheel_radius_m", "m", kAny, "wheel radius"),
    field<&C::base, &B::track_width_m>("kinematics.track_width_m", "m", kAny, "distance between the wheels"),
    field<&C::base, &B::counts_per_rev>("kinematics.encoder_counts_per_rev", "", kAny,
                                        "counts per motor revolution"),
    field<&C::base, &B::gear_ratio>("kinematics.gear_ratio", "", kAny, "motor revolutions per wheel revolution"),
    field<&C::base, &B::max_linear_speed_mps>("limits.max_linear_speed_mps", "m/s", kAny, "speed limit"),
    field<&C::base, &B::max_angular_speed_radps>("limits.max_angular_speed_radps", "rad/s", kAny, "turn rate limit"),
    field<&C::base, &B::max_linear_accel_mps2>("limits.max_linear_accel_mps2", "m/s^2", kAny, "acceleration limit"),
    field<&C::base, &B::max_angular_accel_radps2>("limits.max_angular_accel_radps2", "rad/s^2", kAny,
                                                  "turn acceleration limit"),
    field<&C::base, &B::max_wheel_speed_mps>("limits.max_wheel_speed_mps", "m/s", kAny, "either wheel's limit"),
    field<&C::base, &B::loop_rate_hz>("control.loop_rate_hz", "Hz", kAny, "base-control loop rate"),
    field<&C::base, &B::command_timeout_s>("control.command_timeout_s", "s", kAny,
                                           "no motion command for this long: controlled stop"),
    field<&C::base, &B::nodata_periods>("control.nodata_periods", "", kAny,
                                        "loop periods without drive data: controlled stop"),
    field<&C::base, &B::follower, &F::cruise_speed_mps>("follower.cruise_speed_mps", "m/s", kAny, "segment speed"),
    field<&C::base, &B::follower, &F::rotate_speed_radps>("follower.rotate_speed_radps", "rad/s", kAny,
                                                          "in-place rotation speed"),
    field<&C::base, &B::follower, &F::position_tolerance_m>("follower.position_tolerance_m", "m", kAny,
                                                            "a waypoint is reached within this"),
    field<&C::base, &B::follower, &F::heading_tolerance_rad>("follower.heading_tolerance_rad", "rad", kAny,
                                                             "a rotation is done within this"),
    field<&C::base, &B::follower, &F::heading_gain_per_s>("follower.heading_gain_per_s", "1/s", kAny,
                                                          "heading correction per rad of error"),
    field<&C::base, &B::follower, &F::cross_track_gain_per_m2>("follower.cross_track_gain_per_m2", "1/m^2", kAny,
                                                               "w correction = gain * v * cross-track error"),
    field<&C::base, &B::follower, &F::realign_threshold_rad>("follower.realign_threshold_rad", "rad", kAny,
                                                             "heading error that interrupts a segment"),
};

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
  if (std::string e = yaml_config::read_table<C>(root, kFields, out, "", yaml_config::Presence::kOptional); !e.empty()) {
    return e;
  }
  const ConfigError err = validate(out.base);
  if (err != ConfigError::kOk) return std::string(describe(err)) + "; got " + values_of(err, out.base);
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

void print_base_config(std::ostream& out, const LoadedBaseConfig& c, const std::string& prefix,
                       const yaml_config::Origins& origins) {
  yaml_config::print_table<C>(out, kFields, c, prefix, origins);
}

}  // namespace nbvscout::base
