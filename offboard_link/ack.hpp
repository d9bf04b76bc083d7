// Ack: the application-level acknowledgement.
//   base -> robot: acked_type kLocalModel, id = highest model_seq received
//     (cumulative: every model up to id is safe offboard and may leave the
//     robot's resend ring); acked_type kStatus, id = that frame's sequence
//     (the heartbeat reply).
//   robot -> base: acked_type kCommand, id = command_id, with the outcome
//     (accepted, clamped to the limits, or rejected).
//
// Payload layout: u8 acked type | varint id | u8 result. O(1), no memory.
#pragma once

#include <cstdint>
#include <span>

#include "offboard_link/codec_status.hpp"
#include "offboard_link/wire_format.hpp"

namespace nbvscout::link {

enum class AckResult : std::uint8_t { kAccepted = 0, kClamped = 1, kRejected = 2 };

struct Ack {
  MessageType acked_type = MessageType::kLocalModel;
  std::uint64_t id = 0;
  AckResult result = AckResult::kAccepted;
};

EncodeResult encode_ack(const Ack& ack, std::span<std::uint8_t> out) noexcept;
CodecStatus decode_ack(std::span<const std::uint8_t> in, Ack& ack) noexcept;

}  // namespace nbvscout::link
