#include "offboard_link/hello.hpp"

#include "offboard_link/byte_reader.hpp"
#include "offboard_link/byte_writer.hpp"

namespace nbvscout::link {

EncodeResult encode_hello(const Hello& h, std::span<std::uint8_t> out) noexcept {
  ByteWriter w(out);
  w.bytes(h.nonce);
  w.u64le(h.boot_id);
  if (!w.ok()) return {CodecStatus::kBufferTooSmall, 0};
  return {CodecStatus::kOk, w.size()};
}

CodecStatus decode_hello(std::span<const std::uint8_t> in, Hello& h) noexcept {
  ByteReader r(in);
  r.bytes(h.nonce);
  h.boot_id = r.u64le();
  return reader_status(r);
}

}  // namespace nbvscout::link
