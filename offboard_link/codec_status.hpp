// The result of encoding or decoding one payload, with its explanation.
//
// Decoders report the first fault they meet and leave the output in an
// unspecified but valid state; encoders refuse values the format cannot
// carry instead of silently wrapping them. O(1), no memory.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string_view>

#include "offboard_link/byte_reader.hpp"

namespace nbvscout::link {

enum class [[nodiscard]] CodecStatus : std::uint8_t {
  kOk,
  kTruncated,       // payload ends inside a field
  kTrailingBytes,   // bytes left after the last field
  kBadVarint,       // over-long or non-canonical varint
  kOutOfRange,      // a value beyond what the field may hold
  kTooMany,         // a count beyond the fixed capacity
  kBadEnum,         // an unknown enumerator (command kind, state, ...)
  kUnencodable,     // NaN, infinity or a value beyond its field handed to an encoder
  kInconsistent,    // counts that do not add up (e.g. polyline vertices)
  kBufferTooSmall,  // the encoder's output span is too short
};

[[nodiscard]] constexpr std::string_view describe(CodecStatus s) noexcept {
  switch (s) {
    case CodecStatus::kOk:
      return "ok";
    case CodecStatus::kTruncated:
      return "payload ends inside a field";
    case CodecStatus::kTrailingBytes:
      return "payload has bytes after its last field";
    case CodecStatus::kBadVarint:
      return "payload holds an over-long or non-canonical varint";
    case CodecStatus::kOutOfRange:
      return "payload value out of range";
    case CodecStatus::kTooMany:
      return "payload count exceeds the fixed capacity";
    case CodecStatus::kBadEnum:
      return "payload holds an unknown enumerator";
    case CodecStatus::kUnencodable:
      return "value to encode is NaN, infinite or beyond its field's bound";
    case CodecStatus::kInconsistent:
      return "payload counts are inconsistent";
    case CodecStatus::kBufferTooSmall:
      return "output buffer too small for the payload";
  }
  return "unknown";
}

struct [[nodiscard]] EncodeResult {
  CodecStatus status = CodecStatus::kOk;
  std::size_t size = 0;  // bytes written when status is kOk
};

// The status a decoder reports once its reader has stopped (or finished).
[[nodiscard]] constexpr CodecStatus reader_status(const ByteReader& r) noexcept {
  if (r.malformed()) return CodecStatus::kBadVarint;
  if (!r.ok()) return CodecStatus::kTruncated;
  if (!r.at_end()) return CodecStatus::kTrailingBytes;
  return CodecStatus::kOk;
}

}  // namespace nbvscout::link
