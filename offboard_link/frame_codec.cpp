#include "offboard_link/frame_codec.hpp"

#include <sodium.h>

#include <array>
#include <string_view>

namespace nbvscout::link {

namespace {
constexpr std::string_view kDomain = "nbvscout link v1";
static_assert(kDomain.size() == 16);
static_assert(kTagBytes == crypto_auth_BYTES);
static_assert(kMaxPayloadBytes <= UINT16_MAX);
}  // namespace

void FrameCodec::tag(Direction direction, const SessionContext& context, std::span<const std::uint8_t> body,
                     std::span<std::uint8_t, kTagBytes> out) const noexcept {
  crypto_auth_hmacsha512256_state state;
  crypto_auth_hmacsha512256_init(&state, key_.bytes().data(), key_.bytes().size());
  crypto_auth_hmacsha512256_update(&state, reinterpret_cast<const unsigned char*>(kDomain.data()), kDomain.size());
  const auto dir = static_cast<unsigned char>(direction);
  crypto_auth_hmacsha512256_update(&state, &dir, 1);
  crypto_auth_hmacsha512256_update(&state, context.robot_nonce.data(), context.robot_nonce.size());
  crypto_auth_hmacsha512256_update(&state, context.base_nonce.data(), context.base_nonce.size());
  crypto_auth_hmacsha512256_update(&state, body.data(), body.size());
  crypto_auth_hmacsha512256_final(&state, out.data());
  sodium_memzero(&state, sizeof state);
}

std::size_t FrameCodec::seal(Direction direction, const SessionContext& context, MessageType type,
                             std::uint32_t sequence, std::size_t payload_length,
                             std::span<std::uint8_t> out) const noexcept {
  const std::size_t total = kHeaderBytes + payload_length + kTagBytes;
  if (payload_length > kMaxPayloadBytes || out.size() < total) return 0;
  FrameHeader h;
  h.type = static_cast<std::uint8_t>(type);
  h.sequence = sequence;
  h.payload_length = static_cast<std::uint16_t>(payload_length);
  write_header(h, out);
  const std::size_t body = kHeaderBytes + payload_length;
  tag(direction, context, out.first(body), out.subspan(body).first<kTagBytes>());
  return total;
}

bool FrameCodec::verify(Direction direction, const SessionContext& context,
                        std::span<const std::uint8_t> frame) const noexcept {
  if (frame.size() < kHeaderBytes + kTagBytes) return false;
  const std::size_t body = frame.size() - kTagBytes;
  std::array<std::uint8_t, kTagBytes> expected{};
  tag(direction, context, frame.first(body), expected);
  return crypto_verify_32(expected.data(), frame.data() + body) == 0;
}

}  // namespace nbvscout::link
