// The record framing byte for byte (CRC values computed independently with
// Python's zlib.crc32), every truncation and every flipped bit of a record.
#include <gtest/gtest.h>

#include <cstdint>
#include <vector>

#include "offboard/journal/journal_record.hpp"

namespace nbvscout::journal {
namespace {

using Bytes = std::vector<std::uint8_t>;

TEST(JournalRecord, HandLayout) {
  Bytes out;
  ASSERT_TRUE(encode_record(1, {}, out));
  EXPECT_EQ(out, (Bytes{'N', 'B', 'J', '1', 1, 0, 0, 0, 0, 0x24, 0xDE, 0xDC, 0x89}));
  const Bytes abc{'a', 'b', 'c'};
  ASSERT_TRUE(encode_record(2, abc, out));  // appended after the first
  EXPECT_EQ(Bytes(out.begin() + 13, out.end()),
            (Bytes{'N', 'B', 'J', '1', 2, 3, 0, 0, 0, 'a', 'b', 'c', 0x67, 0xC4, 0xD9, 0x25}));
  std::vector<RawRecord> records;
  const DecodeReport r = decode_records(out, records);
  EXPECT_EQ(r.error, RecordError::kNone);
  EXPECT_EQ(r.intact_bytes, out.size());
  ASSERT_EQ(records.size(), 2U);
  EXPECT_EQ(records[0].type, 1);
  EXPECT_TRUE(records[0].payload.empty());
  EXPECT_EQ(records[1].type, 2);
  EXPECT_EQ(records[1].offset, 13U);
  EXPECT_EQ(Bytes(records[1].payload.begin(), records[1].payload.end()), abc);
  EXPECT_EQ(record_bytes(3), 16U);
}

TEST(JournalRecord, EveryTruncationIsTornNeverARecord) {
  Bytes one;
  ASSERT_TRUE(encode_record(1, Bytes{10, 20, 30, 40, 50}, one));
  for (std::size_t n = 0; n < one.size(); ++n) {
    RawRecord r;
    std::size_t consumed = 99;
    const RecordError e = decode_record(std::span<const std::uint8_t>(one).first(n), r, consumed);
    EXPECT_EQ(e, n < kRecordHeaderBytes ? RecordError::kTruncatedHeader : RecordError::kTruncatedPayload) << n;
    EXPECT_EQ(consumed, 0U);
  }
}

TEST(JournalRecord, EveryFlippedBitIsDetected) {
  Bytes good;
  ASSERT_TRUE(encode_record(1, Bytes{1, 2, 3, 4, 5, 6, 7, 8}, good));
  ASSERT_TRUE(encode_record(2, Bytes{9, 9, 9}, good));
  for (std::size_t bit = 0; bit < 8 * good.size(); ++bit) {
    Bytes bad = good;
    bad[bit / 8] = static_cast<std::uint8_t>(bad[bit / 8] ^ (1U << (bit % 8)));
    std::vector<RawRecord> records;
    const DecodeReport r = decode_records(bad, records);
    EXPECT_NE(r.error, RecordError::kNone) << "bit " << bit;
    const std::size_t record = bit / 8 < 21 ? 0 : 21;
    EXPECT_EQ(r.error_offset, record) << "bit " << bit;
    EXPECT_EQ(records.size(), record == 0 ? 0U : 1U) << "bit " << bit;
  }
}

TEST(JournalRecord, BadMagicAndAbsurdLengthAreNamed) {
  Bytes b{'X', 'B', 'J', '1', 1, 0, 0, 0, 0, 0, 0, 0, 0};
  RawRecord r;
  std::size_t n = 0;
  EXPECT_EQ(decode_record(b, r, n), RecordError::kBadMagic);
  EXPECT_EQ(decode_record(std::span<const std::uint8_t>(b).first(2), r, n), RecordError::kBadMagic);
  b = {'N', 'B', 'J', '1', 1, 0xFF, 0xFF, 0xFF, 0x7F};
  EXPECT_EQ(decode_record(b, r, n), RecordError::kTooLong);
  EXPECT_NE(describe(RecordError::kBadCrc).find("CRC"), std::string_view::npos);
  Bytes big(kMaxRecordPayloadBytes + 1);
  Bytes out{7};
  EXPECT_FALSE(encode_record(1, big, out));
  EXPECT_EQ(out, Bytes{7});
}

TEST(JournalRecord, FindsTheNextIntactRecordPastDamage) {
  Bytes b;
  ASSERT_TRUE(encode_record(1, Bytes{1, 2, 3}, b));
  const std::size_t second = b.size();
  ASSERT_TRUE(encode_record(1, Bytes{'N', 'B', 'J', '1'}, b));  // a payload that looks like a magic
  b[2] ^= 0x10U;
  EXPECT_EQ(find_intact_record(b, 1), second);
  EXPECT_EQ(find_intact_record(b, second + 1), b.size());
  b.back() ^= 1U;
  EXPECT_EQ(find_intact_record(b, 1), b.size());
}

}  // namespace
}  // namespace nbvscout::journal
