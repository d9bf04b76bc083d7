// Configuration of the differential-drive base and its two CiA 402 wheel
// drives, with SI units (config/base.yaml states the same units), and the
// one-time validation done at configure (never in the loop).
//
// Encoder counts are at the motor shaft (counts_per_rev per motor
// revolution, quadrature included); gear_ratio is motor revolutions per
// wheel revolution. Drive velocities on the bus are counts per second,
// accelerations counts per second squared.
//
// Memory: ~250 bytes of plain data. validate() is O(1) and constexpr.
#pragma once

#include <cstdint>
#include <string_view>

namespace nbvscout::base {

struct DriveConfig {
  std::uint8_t node_id = 1;
  bool inverted = false;  // true when positive motor rotation moves the robot backward
};

struct FollowerConfig {
  double cruise_speed_mps = 0.5;        // straight-segment speed (the cap on each waypoint's speed)
  double rotate_speed_radps = 1.5;      // in-place rotation speed
  double position_tolerance_m = 0.01;   // a waypoint is reached within this distance along the segment
  double heading_tolerance_rad = 0.01;  // a rotation is done within this angle
  double heading_gain_per_s = 3.0;      // rad/s of correction per rad of heading error while driving
  double cross_track_gain_per_m2 = 4.0; // w correction = gain * v * cross-track error (1/m^2)
  double realign_threshold_rad = 0.35;  // heading error that interrupts a segment for a rotation
};

struct BaseConfig {
  DriveConfig left{1, false};
  DriveConfig right{2, true};

  // CANopen timing.
  std::uint8_t master_node_id = 127;        // the controller's own heartbeat (0x700 + id), every loop period
  double master_heartbeat_timeout_s = 0.1;  // drives' consumer time for it (0x1016:01); 0 disables
  double heartbeat_period_s = 0.015;        // drives' producer heartbeat time (0x1017)
  std::uint32_t heartbeat_loss_periods = 3; // missing periods before a heartbeat loss
  double sdo_timeout_s = 0.1;
  std::uint32_t sdo_retries = 3;
  double boot_timeout_s = 1.0;              // wait for boot-up / operational after an NMT command
  std::uint32_t boot_retries = 3;

  // Kinematics.
  double wheel_radius_m = 0.1;
  double track_width_m = 0.4;
  double counts_per_rev = 4096.0;
  double gear_ratio = 20.0;

  // Limits.
  double max_linear_speed_mps = 0.5;
  double max_angular_speed_radps = 1.5;
  double max_linear_accel_mps2 = 1.0;
  double max_angular_accel_radps2 = 3.0;
  double max_wheel_speed_mps = 0.6;
  double quick_stop_decel_mps2 = 3.0;  // the drives' quick stop deceleration (0x6085), at the wheel
  double profile_accel_mps2 = 5.0;     // the drives' own ramp (0x6083/0x6084), above the loop's limits

  // Loop and watchdogs.
  double loop_rate_hz = 50.0;
  double command_timeout_s = 0.5;   // no motion command (or keep-alive) for this long: controlled stop
  std::uint32_t nodata_periods = 5; // loop periods without a TPDO from a drive: controlled stop

  FollowerConfig follower;
};

enum class [[nodiscard]] ConfigError : std::uint8_t {
  kOk,
  kNodeIds,
  kHeartbeat,
  kSdo,
  kBoot,
  kGeometry,
  kEncoder,
  kLimits,
  kLoop,
  kFollower,
};

[[nodiscard]] constexpr ConfigError validate(const BaseConfig& c) noexcept {
  const auto node_ok = [](std::uint8_t n) { return n >= 1 && n <= 127; };
  if (!node_ok(c.left.node_id) || !node_ok(c.right.node_id) || !node_ok(c.master_node_id) ||
      c.left.node_id == c.right.node_id || c.master_node_id == c.left.node_id || c.master_node_id == c.right.node_id) {
    return ConfigError::kNodeIds;
  }
  if (!(c.heartbeat_period_s >= 0.001 && c.heartbeat_period_s <= 65.535) || c.heartbeat_loss_periods < 1 ||
      !(c.master_heartbeat_timeout_s == 0.0 ||
        (c.master_heartbeat_timeout_s >= 2.0 / c.loop_rate_hz && c.master_heartbeat_timeout_s <= 65.535))) {
    return ConfigError::kHeartbeat;
  }
  if (!(c.sdo_timeout_s > 0.0 && c.sdo_timeout_s < 10.0)) return ConfigError::kSdo;
  if (!(c.boot_timeout_s > 0.0 && c.boot_timeout_s < 60.0)) return ConfigError::kBoot;
  if (!(c.wheel_radius_m > 0.0 && c.wheel_radius_m < 2.0) || !(c.track_width_m > 0.0 && c.track_width_m < 5.0)) {
    return ConfigError::kGeometry;
  }
  if (!(c.counts_per_rev >= 1.0 && c.counts_per_rev < 1e7) || !(c.gear_ratio > 0.0 && c.gear_ratio < 1e4)) {
    return ConfigError::kEncoder;
  }
  if (!(c.max_linear_speed_mps > 0.0 && c.max_angular_speed_radps > 0.0 && c.max_linear_accel_mps2 > 0.0 &&
        c.max_angular_accel_radps2 > 0.0 && c.max_wheel_speed_mps > 0.0 && c.quick_stop_decel_mps2 > 0.0 &&
        c.profile_accel_mps2 > 0.0)) {
    return ConfigError::kLimits;
  }
  if (!(c.loop_rate_hz >= 1.0 && c.loop_rate_hz <= 1000.0) || !(c.command_timeout_s > 0.0) ||
      c.nodata_periods < 1) {
    return ConfigError::kLoop;
  }
  const FollowerConfig& f = c.follower;
  if (!(f.cruise_speed_mps > 0.0 && f.rotate_speed_radps > 0.0 && f.position_tolerance_m > 0.0 &&
        f.heading_tolerance_rad > 0.0 && f.heading_gain_per_s >= 0.0 && f.cross_track_gain_per_m2 >= 0.0 &&
        f.realign_threshold_rad > f.heading_tolerance_rad)) {
    return ConfigError::kFollower;
  }
  return ConfigError::kOk;
}

[[nodiscard]] constexpr std::string_view describe(ConfigError e) noexcept {
  switch (e) {
    case ConfigError::kOk:
      return "ok";
    case ConfigError::kNodeIds:
      return "drives.*.node_id and drives.master_node_id must be distinct CANopen node ids 1..127";
    case ConfigError::kHeartbeat:
      return "drives.heartbeat_period_s must be in [0.001, 65.535] s, heartbeat_loss_periods >= 1, "
             "master_heartbeat_timeout_s 0 or at least two loop periods";
    case ConfigError::kSdo:
      return "drives.sdo_timeout_s must be in (0, 10) s";
    case ConfigError::kBoot:
      return "drives.boot_timeout_s must be in (0, 60) s";
    case ConfigError::kGeometry:
      return "kinematics.wheel_radius_m must be in (0, 2) m and track_width_m in (0, 5) m";
    case ConfigError::kEncoder:
      return "kinematics.encoder_counts_per_rev must be >= 1 and gear_ratio > 0";
    case ConfigError::kLimits:
      return "every limits.* value must be > 0";
    case ConfigError::kLoop:
      return "control.loop_rate_hz must be in [1, 1000] Hz, command_timeout_s > 0 s, nodata_periods >= 1";
    case ConfigError::kFollower:
      return "follower.* speeds and tolerances must be > 0, gains >= 0, realign above the heading tolerance";
  }
  return "unknown";
}

}  // namespace nbvscout::base
