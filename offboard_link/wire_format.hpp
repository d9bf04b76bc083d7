// The radio link's frame: layout, limits, message types and the header codec.
//
// Every message between the onboard program (the "robot", TCP client) and the
// offboard NBV process (the "base", TCP server) travels as one frame:
//
//   offset  size  field
//   0       2     magic 'N' 'V'
//   2       1     version (kVersion)
//   3       1     message type (MessageType)
//   4       4     sequence number, u32 LE: 0 for Hello, then 1, 2, ... per
//                 connection and direction, strictly increasing
//   8       2     payload length n, u16 LE, at most kMaxPayloadBytes
//   10      n     payload (one of the *_codec.hpp layouts)
//   10+n    32    tag: HMAC-SHA512-256 (libsodium crypto_auth) under the
//                 pre-shared key, over the session context and bytes 0..10+n
//
// Fixed little-endian fields keep the header decodable before the payload
// is; the payloads use varints (byte_writer.hpp). The version is checked
// before anything else because it fixes the rest of the layout. Which types
// each direction may send is part of the format (allowed()).
//
// Memory: constants and a 10-byte header struct. All calls O(1).
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <span>
#include <string_view>

namespace nbvscout::link {

inline constexpr std::array<std::uint8_t, 2> kMagic{0x4E, 0x56};  // "NV"
inline constexpr std::uint8_t kVersion = 2;  // 2: open sectors (local_model.hpp), beyond-range raw beams (raw_scan.hpp)
inline constexpr std::size_t kHeaderBytes = 10;
inline constexpr std::size_t kTagBytes = 32;  // crypto_auth_BYTES
inline constexpr std::size_t kMaxPayloadBytes = 6144;
inline constexpr std::size_t kMaxFrameBytes = kHeaderBytes + kMaxPayloadBytes + kTagBytes;
inline constexpr std::size_t kNonceBytes = 16;

enum class MessageType : std::uint8_t {
  kHello = 1,
  kLocalModel = 2,
  kRawScan = 3,
  kCommand = 4,
  kStatus = 5,
  kAck = 6,
};

// Who sent the frame. It is part of the authenticated context, so a frame
// reflected back to its sender fails the tag check.
enum class Direction : std::uint8_t { kRobotToBase = 0x52, kBaseToRobot = 0x42 };

[[nodiscard]] constexpr bool known_type(std::uint8_t t) noexcept {
  return t >= static_cast<std::uint8_t>(MessageType::kHello) &&
         t <= static_cast<std::uint8_t>(MessageType::kAck);
}

// The robot sends models, raw scans, status and command acks; the base sends
// commands and model acks. Both open with a Hello.
[[nodiscard]] constexpr bool allowed(Direction d, MessageType t) noexcept {
  switch (t) {
    case MessageType::kHello:
    case MessageType::kAck:
      return true;
    case MessageType::kLocalModel:
    case MessageType::kRawScan:
    case MessageType::kStatus:
      return d == Direction::kRobotToBase;
    case MessageType::kCommand:
      return d == Direction::kBaseToRobot;
  }
  return false;
}

struct FrameHeader {
  std::uint8_t version = kVersion;
  std::uint8_t type = 0;
  std::uint32_t sequence = 0;
  std::uint16_t payload_length = 0;

  [[nodiscard]] std::size_t frame_bytes() const noexcept {
    return kHeaderBytes + payload_length + kTagBytes;
  }
};

enum class [[nodiscard]] HeaderStatus : std::uint8_t {
  kOk,
  kBadMagic,
  kUnknownVersion,
  kTooLong,  // payload length over kMaxPayloadBytes
};

[[nodiscard]] constexpr std::string_view describe(HeaderStatus s) noexcept {
  switch (s) {
    case HeaderStatus::kOk:
      return "ok";
    case HeaderStatus::kBadMagic:
      return "frame does not start with the magic 'NV'";
    case HeaderStatus::kUnknownVersion:
      return "frame has an unknown wire-format version";
    case HeaderStatus::kTooLong:
      return "frame payload length exceeds the maximum";
  }
  return "unknown";
}

// Writes the header into out[0..kHeaderBytes). `out` must hold kHeaderBytes.
constexpr void write_header(const FrameHeader& h, std::span<std::uint8_t> out) noexcept {
  out[0] = kMagic[0];
  out[1] = kMagic[1];
  out[2] = h.version;
  out[3] = h.type;
  for (std::size_t i = 0; i < 4; ++i) out[4 + i] = static_cast<std::uint8_t>(h.sequence >> (8U * i));
  out[8] = static_cast<std::uint8_t>(h.payload_length & 0xFFU);
  out[9] = static_cast<std::uint8_t>(h.payload_length >> 8U);
}

// Reads and checks a header from in[0..kHeaderBytes). `in` must hold
// kHeaderBytes. The type is not checked here: a frame of unknown type is
// still framed, authenticated and then counted.
constexpr HeaderStatus read_header(std::span<const std::uint8_t> in, FrameHeader& h) noexcept {
  if (in[0] != kMagic[0] || in[1] != kMagic[1]) return HeaderStatus::kBadMagic;
  h.version = in[2];
  if (h.version != kVersion) return HeaderStatus::kUnknownVersion;
  h.type = in[3];
  h.sequence = 0;
  for (std::size_t i = 0; i < 4; ++i) h.sequence |= static_cast<std::uint32_t>(in[4 + i]) << (8U * i);
  h.payload_length = static_cast<std::uint16_t>(in[8] | (in[9] << 8U));
  if (h.payload_length > kMaxPayloadBytes) return HeaderStatus::kTooLong;
  return HeaderStatus::kOk;
}

}  // namespace nbvscout::link
