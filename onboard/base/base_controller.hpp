// BaseController: the robot base's control cycle over CANopen, ros2_control
// style: configure() once (validation, derived constants), start() the bring-
// up, then every loop period read() each received frame, update(), write()
// the frames to send. It never allocates, never throws, never blocks, and it
// sees no file descriptor (base_loop.hpp moves its frames to a hal::can::CanBus).
//
// It owns two DriveChannels (NMT + SDO bring-up, PDOs, heartbeat consumer),
// acts as the network's SYNC producer (one SYNC per cycle, after the RPDOs,
// so the drives sample their TPDOs at the same instant) and sends its own
// heartbeat every cycle (the drives watch it, 0x1016), drives the CiA 402
// state machines toward Operation enabled when motion is wanted
// (cia402::enable_command), integrates Odometry from both drives' position
// counts of the same SYNC, and turns motion commands (a twist, a waypoint
// path, an in-place rotation: PathFollower) into wheel velocities through
// VelocityLimiter and DiffDriveKinematics.
//
// Safety, each case counted in status().safety:
//   - no motion command or keep-alive for command_timeout_s: controlled stop
//     (ramp to zero, drives stay enabled);
//   - a drive's heartbeat missing for heartbeat_loss_periods: quick stop of
//     both drives (controlword 0x02), latched;
//   - a drive in Fault (or rebooting unexpectedly): quick stop of the other, latched;
//   - bus-off: nothing can be sent, so the drives, missing the master's
//     heartbeat, stop themselves (fault); after the bus recovers and both
//     heartbeats are back, quick stop, latched;
//   - no TPDO for nodata_periods while the heartbeats are alive: controlled
//     stop, latched.
// A latched stop is released only by a new motion command once its cause is
// gone (the command is rejected, and counted, while it is not); the drives
// are then re-enabled (fault reset where needed) before they move.
//
// Memory: ~2 KiB inline (the path follower's waypoints dominate).
// Complexity: read O(1) per frame, update and write O(1).
#pragma once

#include <cstdint>
#include <optional>
#include <span>

#include "onboard/base/base_config.hpp"
#include "onboard/base/base_status.hpp"
#include "onboard/base/diff_drive_kinematics.hpp"
#include "onboard/base/drive_channel.hpp"
#include "onboard/base/odometry.hpp"
#include "onboard/base/path_follower.hpp"
#include "onboard/base/velocity_limiter.hpp"

namespace nbvscout::base {

class BaseController {
 public:
  enum class [[nodiscard]] CommandResult : std::uint8_t { kAccepted, kRejectedState, kRejectedPath };

  ConfigError configure(const BaseConfig& config) noexcept;
  void start(std::int64_t now_ns) noexcept;

  CommandResult command_velocity(Twist2D twist, std::int64_t now_ns) noexcept;
  CommandResult command_path(std::span<const Waypoint> path, std::optional<double> final_heading_rad,
                             std::int64_t now_ns) noexcept;
  CommandResult command_rotate(double angle_rad, std::int64_t now_ns) noexcept;
  // The offboard side is still there (keeps a path or rotation going).
  void keep_alive(std::int64_t now_ns) noexcept { last_command_ns_ = now_ns; }
  // A controlled stop asked for by the planner (not a safety case).
  void command_stop() noexcept;

  void read(const core::CanFrame& frame, std::int64_t now_ns) noexcept;
  void set_bus_health(BusHealth health) noexcept { status_.bus = health; }
  void update(std::int64_t now_ns) noexcept;
  void write(TxQueue& out) noexcept;
  void note_tx_dropped() noexcept { ++status_.protocol.tx_dropped; }

  [[nodiscard]] const BaseStatus& status() const noexcept { return status_; }
  [[nodiscard]] const DiffDriveKinematics& kinematics() const noexcept { return kinematics_; }
  [[nodiscard]] const PathFollower& follower() const noexcept { return follower_; }
  [[nodiscard]] std::int64_t period_ns() const noexcept { return period_ns_; }

 private:
  enum class Motion : std::uint8_t { kNone, kVelocity, kFollower };

  [[nodiscard]] bool accept_motion(std::int64_t now_ns) noexcept;
  [[nodiscard]] bool cause_cleared() const noexcept;
  void latch(HaltReason reason) noexcept;
  void check_safety(std::int64_t now_ns) noexcept;
  void update_odometry() noexcept;
  void command_drives(double dt) noexcept;
  void refresh_status() noexcept;

  BaseConfig config_{};
  DiffDriveKinematics kinematics_{};
  VelocityLimiter limiter_{};
  PathFollower follower_{};
  Odometry odometry_{};
  DriveChannel left_{};
  DriveChannel right_{};
  TxQueue pending_{};
  BaseStatus status_{};
  Twist2D velocity_target_{};
  std::int64_t period_ns_ = 20'000'000;
  std::int64_t command_timeout_ns_ = 500'000'000;
  std::int64_t nodata_ns_ = 100'000'000;
  std::int64_t last_command_ns_ = 0;
  std::int64_t last_update_ns_ = 0;
  std::uint64_t left_sequence_ = 0;
  std::uint64_t right_sequence_ = 0;
  std::uint64_t boots_seen_ = 0;
  std::uint16_t left_controlword_ = 0;
  std::uint16_t right_controlword_ = 0;
  std::int32_t left_target_ = 0;
  std::int32_t right_target_ = 0;
  Motion motion_ = Motion::kNone;
  bool configured_ = false;
  bool started_ = false;
  bool want_enabled_ = false;
  bool left_fault_ = false;
  bool right_fault_ = false;
  bool nodata_ = false;
  bool have_updated_ = false;
};

}  // namespace nbvscout::base
