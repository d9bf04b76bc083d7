#include "offboard/journal/journal_record.hpp"

#include <zlib.h>

#include <algorithm>

namespace nbvscout::journal {

namespace {

std::uint32_t get_u32(std::span<const std::uint8_t> b, std::size_t at) noexcept {
  std::uint32_t v = 0;
  for (std::size_t i = 0; i < 4; ++i) v |= static_cast<std::uint32_t>(b[at + i]) << (8U * i);
  return v;
}

void put_u32(std::vector<std::uint8_t>& out, std::uint32_t v) {
  for (std::size_t i = 0; i < 4; ++i) out.push_back(static_cast<std::uint8_t>(v >> (8U * i)));
}

std::uint32_t crc32_of(std::span<const std::uint8_t> bytes) noexcept {
  uLong crc = crc32(0L, Z_NULL, 0);
  // zlib's length is a uInt: feed large spans in pieces.
  constexpr std::size_t kChunk = 1U << 30;
  for (std::size_t at = 0; at < bytes.size(); at += kChunk) {
    const std::size_t n = std::min(kChunk, bytes.size() - at);
    crc = crc32(crc, bytes.data() + at, static_cast<uInt>(n));
  }
  return static_cast<std::uint32_t>(crc);
}

}  // namespace

std::string_view describe(RecordError e) noexcept {
  switch (e) {
    case RecordError::kNone:
      return "none";
    case RecordError::kTruncatedHeader:
      return "record header cut short (torn write)";
    case RecordError::kBadMagic:
      return "record does not start with the journal magic";
    case RecordError::kTooLong:
      return "record payload length beyond 16 MiB";
    case RecordError::kTruncatedPayload:
      return "record payload cut short (torn write)";
    case RecordError::kBadCrc:
      return "record CRC-32 does not match (corrupt or half-written)";
  }
  return "unknown record error";
}

bool encode_record(std::uint8_t type, std::span<const std::uint8_t> payload, std::vector<std::uint8_t>& out) {
  if (payload.size() > kMaxRecordPayloadBytes) return false;
  const std::size_t begin = out.size();
  out.reserve(begin + record_bytes(payload.size()));
  put_u32(out, kRecordMagic);
  out.push_back(type);
  put_u32(out, static_cast<std::uint32_t>(payload.size()));
  out.insert(out.end(), payload.begin(), payload.end());
  put_u32(out, crc32_of(std::span<const std::uint8_t>(out).subspan(begin)));
  return true;
}

RecordError decode_record(std::span<const std::uint8_t> in, RawRecord& out, std::size_t& consumed) noexcept {
  consumed = 0;
  if (in.size() >= 4 && get_u32(in, 0) != kRecordMagic) return RecordError::kBadMagic;
  if (in.size() < kRecordHeaderBytes) {
    // A torn header: what is there must still be a prefix of the magic.
    constexpr std::uint8_t kMagic[4] = {0x4E, 0x42, 0x4A, 0x31};
    for (std::size_t i = 0; i < in.size() && i < 4; ++i) {
      if (in[i] != kMagic[i]) return RecordError::kBadMagic;
    }
    return RecordError::kTruncatedHeader;
  }
  const std::size_t length = get_u32(in, 5);
  if (length > kMaxRecordPayloadBytes) return RecordError::kTooLong;
  const std::size_t total = record_bytes(length);
  if (in.size() < total) return RecordError::kTruncatedPayload;
  const std::size_t crc_at = kRecordHeaderBytes + length;
  if (crc32_of(in.first(crc_at)) != get_u32(in, crc_at)) return RecordError::kBadCrc;
  out.type = in[4];
  out.payload = in.subspan(kRecordHeaderBytes, length);
  consumed = total;
  return RecordError::kNone;
}

DecodeReport decode_records(std::span<const std::uint8_t> in, std::vector<RawRecord>& out) {
  DecodeReport report;
  std::size_t at = 0;
  while (at < in.size()) {
    RawRecord r;
    std::size_t n = 0;
    const RecordError e = decode_record(in.subspan(at), r, n);
    if (e != RecordError::kNone) {
      report.error = e;
      report.error_offset = at;
      break;
    }
    r.offset = at;
    out.push_back(r);
    at += n;
  }
  report.intact_bytes = at;
  return report;
}

std::size_t find_intact_record(std::span<const std::uint8_t> in, std::size_t from) noexcept {
  for (std::size_t at = from; at + kRecordHeaderBytes <= in.size(); ++at) {
    if (get_u32(in, at) != kRecordMagic) continue;
    RawRecord r;
    std::size_t n = 0;
    if (decode_record(in.subspan(at), r, n) == RecordError::kNone) return at;
  }
  return in.size();
}

}  // namespace nbvscout::journal
