// CANopen network management (CiA 301 section 7.2.8): the NMT command frame
// and the heartbeat / boot-up frame.
//
// NMT: id 0x000, two bytes {command, node} (node 0 addresses every node).
// Heartbeat: id 0x700+n, one byte, the producer's NMT state; a boot-up
// message is a heartbeat with state 0. A drive sends heartbeats every
// 0x1017 milliseconds once that object is non-zero.
//
// Complexity: O(1), no state.
#pragma once

#include <cstdint>
#include <optional>

#include "core/can_frame.hpp"
#include "onboard/canopen/cob_id.hpp"

namespace nbvscout::canopen {

enum class NmtCommand : std::uint8_t {
  kStart = 0x01,
  kStop = 0x02,
  kEnterPreOperational = 0x80,
  kResetNode = 0x81,
  kResetCommunication = 0x82,
};

enum class NmtState : std::uint8_t {
  kBootUp = 0x00,
  kStopped = 0x04,
  kOperational = 0x05,
  kPreOperational = 0x7F,
};

[[nodiscard]] constexpr core::CanFrame encode_nmt(NmtCommand command, std::uint8_t node) noexcept {
  core::CanFrame f;
  f.id = kNmtId;
  f.len = 2;
  f.data[0] = static_cast<std::uint8_t>(command);
  f.data[1] = node;
  return f;
}

struct NmtRequest {
  NmtCommand command = NmtCommand::kStart;
  std::uint8_t node = 0;  // 0: all nodes
};

[[nodiscard]] constexpr std::optional<NmtRequest> decode_nmt(const core::CanFrame& f) noexcept {
  if (!f.is_standard_data() || f.id != kNmtId || f.len != 2) return std::nullopt;
  switch (f.data[0]) {
    case 0x01:
    case 0x02:
    case 0x80:
    case 0x81:
    case 0x82:
      return NmtRequest{static_cast<NmtCommand>(f.data[0]), f.data[1]};
    default:
      return std::nullopt;
  }
}

[[nodiscard]] constexpr core::CanFrame encode_heartbeat(std::uint8_t node, NmtState state) noexcept {
  core::CanFrame f;
  f.id = cob_id(kHeartbeatBase, node);
  f.len = 1;
  f.data[0] = static_cast<std::uint8_t>(state);
  return f;
}

// The state in a heartbeat frame from `node`, or nullopt for any other frame
// (including a heartbeat with an undefined state byte).
[[nodiscard]] constexpr std::optional<NmtState> decode_heartbeat(const core::CanFrame& f,
                                                                 std::uint8_t node) noexcept {
  if (!f.is_standard_data() || f.id != cob_id(kHeartbeatBase, node) || f.len != 1) return std::nullopt;
  switch (f.data[0] & 0x7FU) {
    case 0x00:
    case 0x04:
    case 0x05:
    case 0x7F:
      return static_cast<NmtState>(f.data[0] & 0x7FU);
    default:
      return std::nullopt;
  }
}

}  // namespace nbvscout::canopen
