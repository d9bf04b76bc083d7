// The resend ring: order, cumulative acks, wrap-around and the full policy.
#include <gtest/gtest.h>

#include <vector>

#include "offboard_link/resend_ring.hpp"

namespace nbvscout::link {
namespace {

std::vector<std::uint8_t> record_of(std::uint32_t seq, std::size_t n) {
  return std::vector<std::uint8_t>(n, static_cast<std::uint8_t>(seq));
}

void send_all(ResendRing& r) {
  while (r.has_unsent()) r.mark_sent();
}

TEST(ResendRing, KeepsOrderUntilAcked) {
  ResendRingStorage<4, 64> storage;
  ResendRing r(storage);
  for (std::uint32_t s = 1; s <= 3; ++s) ASSERT_EQ(r.push(s, record_of(s, 10)), ResendRing::Push::kStored);
  EXPECT_EQ(r.size(), 3U);
  EXPECT_EQ(r.bytes_used(), 30U);
  EXPECT_EQ(r.record(0).seq, 1U);
  EXPECT_EQ(r.payload(2)[0], 3);
  EXPECT_EQ(r.ack_through(3), 0U);  // nothing sent yet: nothing can be acked
  r.mark_sent();
  r.mark_sent();
  EXPECT_EQ(r.ack_through(1), 1U);
  EXPECT_EQ(r.record(0).seq, 2U);
  EXPECT_EQ(r.sent(), 1U);
  EXPECT_EQ(r.ack_through(5), 1U);  // only what was sent
  EXPECT_EQ(r.size(), 1U);
  EXPECT_EQ(r.record(0).seq, 3U);
  EXPECT_EQ(r.bytes_used(), 10U);
}

TEST(ResendRing, FullKeepsTheOldestAndRefusesNew) {
  ResendRingStorage<3, 1000> storage;
  ResendRing r(storage);
  for (std::uint32_t s = 1; s <= 3; ++s) ASSERT_EQ(r.push(s, record_of(s, 5)), ResendRing::Push::kStored);
  EXPECT_EQ(r.push(4, record_of(4, 5)), ResendRing::Push::kFull);
  EXPECT_EQ(r.size(), 3U);
  EXPECT_EQ(r.record(0).seq, 1U);
  EXPECT_EQ(r.record(2).seq, 3U);
  EXPECT_EQ(r.payload(0)[0], 1);  // not overwritten
  r.mark_sent();
  EXPECT_EQ(r.ack_through(1), 1U);
  EXPECT_EQ(r.push(4, record_of(4, 5)), ResendRing::Push::kStored);
}

TEST(ResendRing, ByteSpaceFullAndWrapAround) {
  ResendRingStorage<16, 100> storage;
  ResendRing r(storage);
  ASSERT_EQ(r.push(1, record_of(1, 40)), ResendRing::Push::kStored);  // [0, 40)
  ASSERT_EQ(r.push(2, record_of(2, 40)), ResendRing::Push::kStored);  // [40, 80)
  EXPECT_EQ(r.push(3, record_of(3, 30)), ResendRing::Push::kFull);    // 20 left at the end, 0 before head
  send_all(r);
  EXPECT_EQ(r.ack_through(1), 1U);                                     // head now at 40
  ASSERT_EQ(r.push(3, record_of(3, 30)), ResendRing::Push::kStored);  // wraps to [0, 30)
  EXPECT_EQ(r.record(1).offset, 0U);
  EXPECT_EQ(r.push(4, record_of(4, 15)), ResendRing::Push::kFull);    // [30, 40) is only 10
  ASSERT_EQ(r.push(4, record_of(4, 10)), ResendRing::Push::kStored);  // exactly fills [30, 40)
  EXPECT_EQ(r.push(5, record_of(5, 1)), ResendRing::Push::kFull);
  EXPECT_EQ(r.payload(1)[29], 3);
  EXPECT_EQ(r.payload(2)[0], 4);
  send_all(r);
  EXPECT_EQ(r.ack_through(4), 3U);
  EXPECT_TRUE(r.empty());
  ASSERT_EQ(r.push(5, record_of(5, 100)), ResendRing::Push::kStored);  // the whole ring
}

TEST(ResendRing, RejectsBadRecords) {
  ResendRingStorage<4, 50> storage;
  ResendRing r(storage);
  EXPECT_EQ(r.push(1, {}), ResendRing::Push::kBadRecord);
  EXPECT_EQ(r.push(1, record_of(1, 51)), ResendRing::Push::kBadRecord);
  ASSERT_EQ(r.push(5, record_of(5, 10)), ResendRing::Push::kStored);
  EXPECT_EQ(r.push(5, record_of(5, 10)), ResendRing::Push::kBadRecord);  // seq must increase
  EXPECT_EQ(r.push(4, record_of(4, 10)), ResendRing::Push::kBadRecord);
}

TEST(ResendRing, RewindMakesEveryRecordDueAgainAndCountsSends) {
  ResendRingStorage<8, 200> storage;
  ResendRing r(storage);
  for (std::uint32_t s = 1; s <= 4; ++s) ASSERT_EQ(r.push(s, record_of(s, 8)), ResendRing::Push::kStored);
  r.mark_sent();
  r.mark_sent();
  EXPECT_EQ(r.sent(), 2U);
  r.rewind();
  EXPECT_EQ(r.sent(), 0U);
  EXPECT_TRUE(r.has_unsent());
  send_all(r);
  EXPECT_EQ(r.record(0).sends, 2U);
  EXPECT_EQ(r.record(3).sends, 1U);
  r.mark_sent();  // nothing left: no effect
  EXPECT_EQ(r.sent(), 4U);
}

TEST(ResendRing, LongRunStaysConsistent) {
  ResendRingStorage<32, 1000> storage;
  ResendRing r(storage);
  std::uint32_t next = 1;
  std::uint32_t acked = 0;
  std::size_t dropped = 0;
  for (int step = 0; step < 5000; ++step) {
    const std::size_t n = 1 + static_cast<std::size_t>((step * 37) % 97);
    if (r.push(next, record_of(next, n)) == ResendRing::Push::kStored) {
      ++next;
    } else {
      ++dropped;
    }
    if (step % 3 == 0) {
      send_all(r);
      const std::uint32_t upto = acked + 2;
      const std::size_t before = r.size();
      const std::size_t popped = r.ack_through(upto);
      EXPECT_LE(popped, before);
      acked = r.empty() ? next - 1 : r.record(0).seq - 1;
    }
    std::size_t sum = 0;
    for (std::size_t i = 0; i < r.size(); ++i) {
      const std::span<const std::uint8_t> p = r.payload(i);
      ASSERT_EQ(p.front(), static_cast<std::uint8_t>(r.record(i).seq));
      ASSERT_EQ(p.back(), static_cast<std::uint8_t>(r.record(i).seq));
      if (i > 0) {
        ASSERT_EQ(r.record(i).seq, r.record(i - 1).seq + 1);
      }
      sum += p.size();
    }
    ASSERT_EQ(sum, r.bytes_used());
  }
  EXPECT_GT(dropped, 0U);
}

}  // namespace
}  // namespace nbvscout::link
