// EmulatedDrive: one CiA 402 wheel drive in profile velocity mode, as seen on
// its CANopen interface, for tests and the drive emulator.
//
// It speaks what a real drive (Maxon EPOS, Roboteq, ...) speaks to this
// project's master: NMT (start, stop, pre-operational, reset communication,
// reset node; a boot-up message after each reset), an expedited SDO server
// over the objects 0x1000, 0x1001, 0x1017, 0x1800:02, 0x1801:02, 0x6040,
// 0x6041, 0x6060, 0x6061, 0x6064, 0x606C, 0x6083, 0x6084, 0x6085, 0x60FF
// and 0x1016:01 (aborts for anything else, wrong sizes, read-only writes,
// bad values),
// RPDO1 (controlword, target velocity), TPDO1/TPDO2 on SYNC when their
// transmission type is synchronous, and heartbeats every 0x1017 ms. When
// 0x1016:01 names a node and a time, a missing heartbeat of that node (the
// master) faults the drive (EMCY 0x8130, fault reaction: quick stop ramp),
// as a drive configured to stop on a communication error does. Its power
// state machine is canopen::cia402::Cia402Device, the same code a test of
// the master checks against the standard. The motor follows the target
// velocity with the profile acceleration (0x6083/0x6084) only in Operation
// enabled with mode 3 and NMT operational, brakes at the quick stop
// deceleration (0x6085) in Quick stop active and Fault reaction active, and
// stands still otherwise. Reported positions get optional Gaussian encoder
// noise (not accumulated). Faults (with an EMCY frame) and silence (nothing
// transmitted, frames still received) are injected on request.
//
// This is simulation code: it may allocate. Complexity: O(1) per frame and
// per advance step.
#pragma once

#include <cstdint>
#include <random>
#include <vector>

#include "core/can_frame.hpp"
#include "onboard/canopen/cia402_device.hpp"
#include "onboard/canopen/nmt.hpp"
#include "onboard/canopen/sdo.hpp"

namespace nbvscout::drive_emulator {

struct EmulatedDriveOptions {
  std::uint8_t node_id = 1;
  double encoder_noise_counts = 0.0;  // standard deviation of the reported position, counts
  std::uint32_t seed = 1;
};

class EmulatedDrive {
 public:
  using Frames = std::vector<core::CanFrame>;

  explicit EmulatedDrive(const EmulatedDriveOptions& options);

  void power_on(std::int64_t now_ns, Frames& out);
  void on_frame(const core::CanFrame& f, std::int64_t now_ns, Frames& out);
  // Integrates the motor over dt seconds.
  void advance(double dt);
  // Sends a heartbeat when one is due.
  void poll(std::int64_t now_ns, Frames& out);

  void inject_fault(std::uint16_t error_code, Frames& out);
  void set_silent(bool silent) { silent_ = silent; }

  [[nodiscard]] std::uint8_t node_id() const { return node_; }
  [[nodiscard]] double position_counts() const { return position_; }
  [[nodiscard]] double velocity_counts() const { return velocity_; }
  [[nodiscard]] std::int32_t target_velocity() const { return target_velocity_; }
  [[nodiscard]] canopen::NmtState nmt_state() const { return nmt_; }
  [[nodiscard]] const canopen::cia402::Cia402Device& device() const { return device_; }
  [[nodiscard]] std::int8_t mode() const { return mode_; }
  [[nodiscard]] std::uint16_t heartbeat_ms() const { return heartbeat_ms_; }
  [[nodiscard]] bool silent() const { return silent_; }
  // Times (ns) of the first quick stop controlword received since arm_quick_stop_watch().
  void arm_quick_stop_watch() { quick_stop_ns_ = -1; }
  [[nodiscard]] std::int64_t quick_stop_ns() const { return quick_stop_ns_; }
  [[nodiscard]] std::uint32_t master_heartbeat_losses() const { return master_heartbeat_losses_; }

 private:
  void emit(const core::CanFrame& f, Frames& out) const;
  void handle_sdo(const canopen::SdoRequest& r, Frames& out);
  void reset_communication(std::int64_t now_ns, Frames& out);
  [[nodiscard]] std::int32_t reported_position();

  std::mt19937 rng_;
  std::normal_distribution<double> noise_{0.0, 1.0};
  double noise_sigma_ = 0.0;
  double position_ = 0.0;  // counts, exact
  double velocity_ = 0.0;  // counts/s
  std::int64_t next_heartbeat_ns_ = 0;
  std::int64_t quick_stop_ns_ = -1;
  std::int64_t master_heartbeat_ns_ = -1;  // last heartbeat of the consumed node; -1: none yet
  std::uint32_t consumer_heartbeat_ = 0;    // 0x1016:01: node << 16 | time in ms
  std::uint32_t profile_accel_ = 200000;
  std::uint32_t profile_decel_ = 200000;
  std::uint32_t quick_stop_decel_ = 400000;
  std::int32_t target_velocity_ = 0;
  canopen::cia402::Cia402Device device_;
  canopen::NmtState nmt_ = canopen::NmtState::kBootUp;
  std::uint16_t heartbeat_ms_ = 0;
  std::uint16_t error_code_ = 0;
  std::uint8_t tpdo1_type_ = 255;
  std::uint8_t tpdo2_type_ = 255;
  std::int8_t mode_ = 0;
  std::uint8_t node_;
  std::uint32_t master_heartbeat_losses_ = 0;
  bool silent_ = false;
};

}  // namespace nbvscout::drive_emulator
