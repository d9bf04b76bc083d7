#include "offboard_link/ack.hpp"

#include "offboard_link/byte_reader.hpp"
#include "offboard_link/byte_writer.hpp"

namespace nbvscout::link {

EncodeResult encode_ack(const Ack& a, std::span<std::uint8_t> out) noexcept {
  if (!known_type(static_cast<std::uint8_t>(a.acked_type)) || a.result > AckResult::kRejected) {
    return {CodecStatus::kBadEnum, 0};
  }
  ByteWriter w(out);
  w.u8(static_cast<std::uint8_t>(a.acked_type));
  w.varint(a.id);
  w.u8(static_cast<std::uint8_t>(a.result));
  if (!w.ok()) return {CodecStatus::kBufferTooSmall, 0};
  return {CodecStatus::kOk, w.size()};
}

CodecStatus decode_ack(std::span<const std::uint8_t> in, Ack& a) noexcept {
  ByteReader r(in);
  const std::uint8_t type = r.u8();
  a.id = r.varint();
  const std::uint8_t result = r.u8();
  if (!r.ok()) return reader_status(r);
  if (!known_type(type) || result > static_cast<std::uint8_t>(AckResult::kRejected)) return CodecStatus::kBadEnum;
  a.acked_type = static_cast<MessageType>(type);
  a.result = static_cast<AckResult>(result);
  return reader_status(r);
}

}  // namespace nbvscout::link
