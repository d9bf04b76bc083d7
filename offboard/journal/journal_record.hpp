// The journal's record framing: each record is
//   u32 magic "NBJ1" | u8 type | u32 payload length | payload | u32 CRC-32
// (little-endian), the CRC-32 (zlib's crc32, IEEE 802.3 polynomial) taken
// over the header and the payload. A write-ahead journal is only ever cut at
// its end by a crash, so decoding reads records from the start and stops at
// the first one that is incomplete or does not verify, reporting where and
// why; everything before it is intact. find_intact_record() tells a torn
// tail (nothing intact after the bad record) from damage in the middle.
//
// Pure: no file descriptor. Memory: encode appends to the caller's vector;
// decode returns spans into the caller's buffer (one RawRecord per record).
// encode is O(payload), decode_records O(bytes), find_intact_record
// O(bytes) scanning plus O(record) per magic it meets.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <string_view>
#include <vector>

namespace nbvscout::journal {

inline constexpr std::uint32_t kRecordMagic = 0x314A424EU;  // "NBJ1" as bytes on disk
inline constexpr std::size_t kRecordHeaderBytes = 9;
inline constexpr std::size_t kRecordTrailerBytes = 4;
inline constexpr std::size_t kMaxRecordPayloadBytes = std::size_t{1} << 24;  // 16 MiB

enum class RecordError : std::uint8_t {
  kNone,
  kTruncatedHeader,   // the bytes end inside a header
  kBadMagic,          // the header does not start with the magic
  kTooLong,           // a payload length beyond kMaxRecordPayloadBytes
  kTruncatedPayload,  // the bytes end inside the payload or its CRC
  kBadCrc,            // the CRC does not match: a flipped bit or a half-written record
};

[[nodiscard]] std::string_view describe(RecordError e) noexcept;

struct RawRecord {
  std::uint8_t type = 0;
  std::span<const std::uint8_t> payload;
  std::size_t offset = 0;  // of the record's first byte in the buffer
};

struct DecodeReport {
  std::size_t intact_bytes = 0;  // the intact prefix: every record before error_offset
  RecordError error = RecordError::kNone;
  std::size_t error_offset = 0;  // the first bad record (= intact_bytes when error != kNone)
};

[[nodiscard]] constexpr std::size_t record_bytes(std::size_t payload) noexcept {
  return kRecordHeaderBytes + payload + kRecordTrailerBytes;
}

// Appends one record to out; false (out unchanged) if the payload is too long.
[[nodiscard]] bool encode_record(std::uint8_t type, std::span<const std::uint8_t> payload,
                                 std::vector<std::uint8_t>& out);

// Decodes the record at the start of in; on kNone, consumed = its size.
[[nodiscard]] RecordError decode_record(std::span<const std::uint8_t> in, RawRecord& out, std::size_t& consumed) noexcept;

// Decodes records from the start until the end or the first bad one.
[[nodiscard]] DecodeReport decode_records(std::span<const std::uint8_t> in, std::vector<RawRecord>& out);

// The offset of the first intact record starting at or after from, or
// in.size() if there is none.
[[nodiscard]] std::size_t find_intact_record(std::span<const std::uint8_t> in, std::size_t from) noexcept;

}  // namespace nbvscout::journal
