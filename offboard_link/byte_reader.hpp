// ByteReader: bounded little-endian and varint input from a span.
//
// The inverse of byte_writer.hpp, for untrusted bytes. It never reads past
// the span. A varint must be canonical: at most 10 bytes, no value bits above
// 64, and no redundant trailing zero group (so every value has exactly one
// encoding, and decode(encode(x)) == x and encode(decode(b)) == b both hold).
// Any failure latches ok() false and yields zeros from then on.
//
// Memory: a span and two words. Every call O(1).
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>

namespace nbvscout::link {

[[nodiscard]] constexpr std::int64_t zigzag_decode(std::uint64_t v) noexcept {
  return static_cast<std::int64_t>(v >> 1U) ^ -static_cast<std::int64_t>(v & 1U);
}

class ByteReader {
 public:
  explicit constexpr ByteReader(std::span<const std::uint8_t> in) noexcept : in_(in) {}

  constexpr std::uint8_t u8() noexcept {
    if (!have(1)) return 0;
    return in_[pos_++];
  }
  constexpr std::uint32_t u32le() noexcept {
    if (!have(4)) return 0;
    std::uint32_t v = 0;
    for (std::size_t i = 0; i < 4; ++i) v |= static_cast<std::uint32_t>(in_[pos_++]) << (8U * i);
    return v;
  }
  constexpr std::uint64_t u64le() noexcept {
    if (!have(8)) return 0;
    std::uint64_t v = 0;
    for (std::size_t i = 0; i < 8; ++i) v |= static_cast<std::uint64_t>(in_[pos_++]) << (8U * i);
    return v;
  }
  constexpr std::uint64_t varint() noexcept {
    std::uint64_t v = 0;
    for (std::size_t i = 0; i < 10; ++i) {
      if (!have(1)) return 0;
      const std::uint8_t b = in_[pos_++];
      const std::uint64_t group = b & 0x7FU;
      if (i == 9 && group > 1U) return bad();  // bits above 64
      v |= group << (7U * i);
      if ((b & 0x80U) == 0) {
        if (i > 0 && group == 0) return bad();  // non-canonical (redundant zero group)
        return v;
      }
    }
    return bad();  // more than 10 bytes
  }
  constexpr std::int64_t zigzag() noexcept { return zigzag_decode(varint()); }
  // Copies out.size() bytes.
  constexpr void bytes(std::span<std::uint8_t> out) noexcept {
    if (!have(out.size())) return;
    for (std::uint8_t& x : out) x = in_[pos_++];
  }
  constexpr void fail() noexcept { ok_ = false; }

  [[nodiscard]] constexpr bool ok() const noexcept { return ok_; }
  [[nodiscard]] constexpr bool at_end() const noexcept { return pos_ == in_.size(); }
  [[nodiscard]] constexpr std::size_t remaining() const noexcept { return in_.size() - pos_; }
  [[nodiscard]] constexpr bool malformed() const noexcept { return malformed_; }

 private:
  constexpr bool have(std::size_t n) noexcept {
    if (!ok_ || in_.size() - pos_ < n) {
      ok_ = false;
      return false;
    }
    return true;
  }
  constexpr std::uint64_t bad() noexcept {
    ok_ = false;
    malformed_ = true;
    return 0;
  }

  std::span<const std::uint8_t> in_;
  std::size_t pos_ = 0;
  bool ok_ = true;
  bool malformed_ = false;  // a bad varint, as opposed to running out of bytes
};

}  // namespace nbvscout::link
