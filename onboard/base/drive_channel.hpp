// DriveChannel: the master's view of one CiA 402 wheel drive on CANopen.
//
// It brings the drive up and then keeps its process data:
//   kResetting   NMT reset communication, wait for the boot-up message
//   kConfiguring SDO writes, one at a time: 0x6060 = 3 (profile velocity),
//                0x1017 = heartbeat period (ms), 0x1800:02 = 0x1801:02 = 1
//                (TPDO1/2 synchronous, every SYNC), 0x6083/0x6084 profile
//                acceleration/deceleration and 0x6085 quick stop
//                deceleration (counts/s^2), and 0x1016:01 = the master's
//                node id << 16 | consumer time (ms) when the drive is to
//                watch the master's heartbeat (it stops itself when the
//                master goes quiet, for example bus-off)
//   kStarting    NMT start, wait for a heartbeat saying operational
//   kOperational TPDO1 (statusword, position) and TPDO2 (velocity) decoded,
//                RPDO1 (controlword, target velocity) built on request
//   kFailed      a retry budget ran out or an SDO was aborted
// Timeouts resend the NMT command or SDO request, up to the configured
// retries. A boot-up message after the reset restarts the configuration
// (while operational it means the drive reset itself, and is counted). The heartbeat
// consumer arms on the first heartbeat after 0x1017 is written. Frames for
// other nodes are left alone (on_frame returns false); frames for this node
// that do not decode are counted. Pure: time is an argument, frames to send
// go into the caller's queue.
//
// Memory: ~200 bytes. Complexity: O(1) per call.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>

#include "core/can_frame.hpp"
#include "onboard/base/base_config.hpp"
#include "onboard/canopen/cia402.hpp"
#include "onboard/canopen/heartbeat_consumer.hpp"
#include "onboard/canopen/nmt.hpp"
#include "onboard/canopen/pdo.hpp"
#include "onboard/canopen/sdo.hpp"
#include "onboard/canopen/sdo_client.hpp"
#include "onboard/common/static_vector.hpp"

namespace nbvscout::base {

using TxQueue = common::StaticVector<core::CanFrame, 16>;

struct DriveSetup {
  std::uint8_t node_id = 1;
  std::uint16_t heartbeat_ms = 20;
  std::uint32_t heartbeat_loss_periods = 3;
  std::int64_t sdo_timeout_ns = 100'000'000;
  std::uint32_t sdo_retries = 3;
  std::int64_t boot_timeout_ns = 1'000'000'000;
  std::uint32_t boot_retries = 3;
  std::uint32_t profile_accel_counts = 0;     // counts/s^2
  std::uint32_t quick_stop_decel_counts = 0;  // counts/s^2
  std::uint8_t master_node_id = 127;
  std::uint16_t master_heartbeat_timeout_ms = 0;  // 0: the drive does not watch the master
};

struct DriveCounters {
  std::uint64_t boot_retries = 0;
  std::uint64_t sdo_timeouts = 0;
  std::uint64_t sdo_aborts = 0;
  std::uint64_t unexpected_boots = 0;
  std::uint64_t bad_frames = 0;
  std::uint64_t tpdo1 = 0;
  std::uint64_t tpdo2 = 0;
  std::uint64_t emergencies = 0;
};

class DriveChannel {
 public:
  enum class Phase : std::uint8_t { kOff, kResetting, kConfiguring, kStarting, kOperational, kFailed };

  void configure(const DriveSetup& setup) noexcept;
  void start(std::int64_t now_ns, TxQueue& out) noexcept;  // begins bring-up from kResetting

  bool on_frame(const core::CanFrame& f, std::int64_t now_ns) noexcept;
  void update(std::int64_t now_ns, TxQueue& out) noexcept;
  // True once per heartbeat loss, on the update that detects it.
  [[nodiscard]] bool heartbeat_lost(std::int64_t now_ns) noexcept { return heartbeat_.check(now_ns); }
  void disarm_heartbeat() noexcept { heartbeat_.disarm(); }

  [[nodiscard]] core::CanFrame rpdo(std::uint16_t controlword, std::int32_t velocity) noexcept {
    last_controlword_ = controlword;
    return canopen::encode_rpdo1(setup_.node_id, {controlword, velocity});
  }

  [[nodiscard]] Phase phase() const noexcept { return phase_; }
  [[nodiscard]] bool operational() const noexcept { return phase_ == Phase::kOperational; }
  [[nodiscard]] std::uint8_t node_id() const noexcept { return setup_.node_id; }
  [[nodiscard]] std::uint16_t statusword() const noexcept { return statusword_; }
  [[nodiscard]] canopen::cia402::State cia402_state() const noexcept {
    return canopen::cia402::decode_state(statusword_);
  }
  [[nodiscard]] std::uint16_t last_controlword() const noexcept { return last_controlword_; }
  [[nodiscard]] std::int32_t position() const noexcept { return position_; }
  [[nodiscard]] std::int32_t velocity() const noexcept { return velocity_; }
  [[nodiscard]] std::uint64_t position_sequence() const noexcept { return counters_.tpdo1; }
  [[nodiscard]] std::int64_t last_tpdo_ns() const noexcept { return last_tpdo_ns_; }
  [[nodiscard]] const canopen::HeartbeatConsumer& heartbeat() const noexcept { return heartbeat_; }
  [[nodiscard]] const DriveCounters& counters() const noexcept { return counters_; }
  [[nodiscard]] std::uint32_t last_abort_code() const noexcept { return abort_code_; }
  [[nodiscard]] std::uint16_t emergency_code() const noexcept { return emergency_code_; }

 private:
  struct SdoWrite {
    canopen::SdoAddress address;
    std::uint32_t value = 0;
    std::uint8_t size = 0;
  };
  void send_nmt(canopen::NmtCommand c, std::int64_t now_ns, TxQueue& out) noexcept;
  void send_sdo(std::int64_t now_ns, TxQueue& out) noexcept;

  DriveSetup setup_{};
  std::array<SdoWrite, 8> writes_{};
  std::size_t write_count_ = 0;
  std::size_t next_write_ = 0;
  std::uint32_t attempts_ = 0;
  std::int64_t phase_started_ns_ = 0;
  std::int64_t last_tpdo_ns_ = 0;
  canopen::SdoClient sdo_;
  canopen::HeartbeatConsumer heartbeat_;
  DriveCounters counters_{};
  std::uint32_t abort_code_ = 0;
  std::int32_t position_ = 0;
  std::int32_t velocity_ = 0;
  std::uint16_t statusword_ = 0;
  std::uint16_t last_controlword_ = 0;
  std::uint16_t emergency_code_ = 0;
  bool booted_ = false;
  bool operational_heartbeat_ = false;
  Phase phase_ = Phase::kOff;
};

}  // namespace nbvscout::base
