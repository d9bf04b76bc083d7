// ByteWriter: bounded little-endian and varint output into a caller's span.
//
// The payload codecs write through it. Unsigned integers use LEB128 varints
// (7 bits a byte, low group first, high bit = "more"); signed ones are
// zig-zag mapped first (0, -1, 1, -2, ... -> 0, 1, 2, 3, ...), so small
// magnitudes of either sign take one byte. Writing past the end stores
// nothing and latches ok() false, so a codec checks once at the end.
//
// Memory: a span and two words; never allocates. Every call O(1) (a varint
// is at most 10 bytes).
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>

namespace nbvscout::link {

[[nodiscard]] constexpr std::uint64_t zigzag_encode(std::int64_t v) noexcept {
  return (static_cast<std::uint64_t>(v) << 1U) ^ static_cast<std::uint64_t>(v >> 63);
}

[[nodiscard]] constexpr std::size_t varint_bytes(std::uint64_t v) noexcept {
  std::size_t n = 1;
  while (v >= 0x80U) {
    v >>= 7U;
    ++n;
  }
  return n;
}

class ByteWriter {
 public:
  explicit constexpr ByteWriter(std::span<std::uint8_t> out) noexcept : out_(out) {}

  constexpr void u8(std::uint8_t v) noexcept {
    if (!room(1)) return;
    out_[pos_++] = v;
  }
  constexpr void u32le(std::uint32_t v) noexcept {
    if (!room(4)) return;
    for (std::size_t i = 0; i < 4; ++i) out_[pos_++] = static_cast<std::uint8_t>(v >> (8U * i));
  }
  constexpr void u64le(std::uint64_t v) noexcept {
    if (!room(8)) return;
    for (std::size_t i = 0; i < 8; ++i) out_[pos_++] = static_cast<std::uint8_t>(v >> (8U * i));
  }
  constexpr void varint(std::uint64_t v) noexcept {
    if (!room(varint_bytes(v))) return;
    while (v >= 0x80U) {
      out_[pos_++] = static_cast<std::uint8_t>((v & 0x7FU) | 0x80U);
      v >>= 7U;
    }
    out_[pos_++] = static_cast<std::uint8_t>(v);
  }
  constexpr void zigzag(std::int64_t v) noexcept { varint(zigzag_encode(v)); }
  constexpr void bytes(std::span<const std::uint8_t> b) noexcept {
    if (!room(b.size())) return;
    for (const std::uint8_t x : b) out_[pos_++] = x;
  }
  // Marks the output invalid (a codec found a value it cannot encode).
  constexpr void fail() noexcept { ok_ = false; }

  [[nodiscard]] constexpr bool ok() const noexcept { return ok_; }
  [[nodiscard]] constexpr std::size_t size() const noexcept { return pos_; }

 private:
  constexpr bool room(std::size_t n) noexcept {
    if (!ok_ || out_.size() - pos_ < n) {
      ok_ = false;
      return false;
    }
    return true;
  }

  std::span<std::uint8_t> out_;
  std::size_t pos_ = 0;
  bool ok_ = true;
};

}  // namespace nbvscout::link
