// Hello: the first frame each side sends on a new TCP connection, the
// challenge of a challenge-response handshake that makes replay protection
// hold across reconnects.
//
// Each side picks a fresh random nonce per connection. Every later frame's
// tag covers both nonces (frame_codec.hpp), so a frame recorded on an
// earlier connection fails the tag check on a new one, and within one
// connection the strictly increasing sequence number rejects replays. The
// robot's boot_id (random, drawn once per process start) tells the base
// when the robot's model numbering restarted.
//
// Payload layout: 16 nonce bytes | u64 LE boot_id. O(1), no memory.
#pragma once

#include <array>
#include <cstdint>
#include <span>

#include "offboard_link/codec_status.hpp"
#include "offboard_link/wire_format.hpp"

namespace nbvscout::link {

using Nonce = std::array<std::uint8_t, kNonceBytes>;

struct Hello {
  Nonce nonce{};
  std::uint64_t boot_id = 0;
};

EncodeResult encode_hello(const Hello& hello, std::span<std::uint8_t> out) noexcept;
CodecStatus decode_hello(std::span<const std::uint8_t> in, Hello& hello) noexcept;

}  // namespace nbvscout::link
