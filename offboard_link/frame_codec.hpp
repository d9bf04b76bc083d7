// FrameCodec: seals and verifies frames (wire_format.hpp) with libsodium
// crypto_auth, HMAC-SHA512-256 under the pre-shared key.
//
// The tag covers a context and then the frame's header and payload:
//   "nbvscout link v1" (16 bytes, domain separation) | direction (1) |
//   robot nonce (16) | base nonce (16) | header | payload
// The nonces are those of the connection's Hello frames (hello.hpp); a Hello
// is tagged with the nonces known so far (zeros for the rest). Binding the
// direction rejects frames reflected back to their sender; binding the
// nonces rejects frames replayed from an earlier connection. The tag is
// computed with the multi-part HMAC API (no copy of the frame) and compared
// in constant time (crypto_verify_32).
//
// Memory: the key (32 bytes). seal/verify are O(frame length).
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>

#include "offboard_link/hello.hpp"
#include "offboard_link/link_key.hpp"
#include "offboard_link/wire_format.hpp"

namespace nbvscout::link {

struct SessionContext {
  Nonce robot_nonce{};
  Nonce base_nonce{};
};

// Where a payload goes inside a frame buffer (encode it there, then seal).
[[nodiscard]] inline std::span<std::uint8_t> payload_area(std::span<std::uint8_t> frame) noexcept {
  if (frame.size() <= kHeaderBytes + kTagBytes) return {};
  const std::size_t room = frame.size() - kHeaderBytes - kTagBytes;
  return frame.subspan(kHeaderBytes, room < kMaxPayloadBytes ? room : kMaxPayloadBytes);
}

class FrameCodec {
 public:
  explicit FrameCodec(const LinkKey& key) noexcept : key_(key) {}

  // Writes the header and the tag around the payload already at
  // out[kHeaderBytes, kHeaderBytes + payload_length). Returns the frame
  // size, or 0 if the payload is too long or `out` too small.
  [[nodiscard]] std::size_t seal(Direction direction, const SessionContext& context, MessageType type,
                                 std::uint32_t sequence, std::size_t payload_length,
                                 std::span<std::uint8_t> out) const noexcept;

  // True if the last kTagBytes of `frame` are the tag of the rest under
  // this direction and context.
  [[nodiscard]] bool verify(Direction direction, const SessionContext& context,
                            std::span<const std::uint8_t> frame) const noexcept;

 private:
  void tag(Direction direction, const SessionContext& context, std::span<const std::uint8_t> body,
           std::span<std::uint8_t, kTagBytes> out) const noexcept;

  LinkKey key_;
};

}  // namespace nbvscout::link
