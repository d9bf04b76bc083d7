#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <vector>

#include "onboard/sick/telegram.hpp"
#include "onboard/sick/telegram_framer.hpp"

namespace nbvscout::sick {
namespace {

using Bytes = std::vector<std::uint8_t>;

struct Received {
  TelegramFramer::Event event;
  std::uint8_t address;
  std::uint8_t command;
  Bytes data;
  bool operator==(const Received&) const = default;
};

struct Collector {
  TelegramFramer framer;
  std::vector<Received> got;

  void feed(const Bytes& bytes) {
    framer.feed(bytes, [this](TelegramFramer::Event e, const TelegramView& t) {
      got.push_back(Received{e, t.address, t.command, Bytes(t.data.begin(), t.data.end())});
    });
  }
  void flush() {
    framer.flush([this](TelegramFramer::Event e, const TelegramView& t) {
      got.push_back(Received{e, t.address, t.command, Bytes(t.data.begin(), t.data.end())});
    });
  }
  [[nodiscard]] std::vector<Received> telegrams() const {
    std::vector<Received> t;
    std::copy_if(got.begin(), got.end(), std::back_inserter(t),
                 [](const Received& r) { return r.event == TelegramFramer::Event::kTelegram; });
    return t;
  }
};

Bytes encode(std::uint8_t address, std::uint8_t command, const Bytes& data) {
  Bytes out(kMaxTelegramBytes);
  out.resize(encode_telegram(address, command, data, out));
  return out;
}

Received as_received(std::uint8_t address, std::uint8_t command, const Bytes& data) {
  return Received{TelegramFramer::Event::kTelegram, address, command, data};
}

Bytes concat(std::initializer_list<Bytes> parts) {
  Bytes out;
  for (const Bytes& p : parts) out.insert(out.end(), p.begin(), p.end());
  return out;
}

const Bytes kStatusReply = encode(kLmsToHost, 0xB1, {0x41, 0x42, 0x10});  // data ends with status
const Bytes kStartContinuous{0x02, 0x00, 0x02, 0x00, 0x20, 0x24, 0x34, 0x08};

TEST(TelegramFramer, DecodesDocumentedTelegram) {
  Collector c;
  c.feed(kStartContinuous);
  ASSERT_EQ(c.got.size(), 1U);
  EXPECT_EQ(c.got[0], as_received(0x00, 0x20, {0x24}));
  EXPECT_EQ(c.framer.counters().telegrams, 1U);
  EXPECT_FALSE(c.framer.mid_frame());
}

TEST(TelegramFramer, ReportsAckAndNakBeforeReplies) {
  Collector c;
  c.feed(concat({{kAck}, kStatusReply, {kNak}}));
  ASSERT_EQ(c.got.size(), 3U);
  EXPECT_EQ(c.got[0].event, TelegramFramer::Event::kAckByte);
  EXPECT_EQ(c.got[1], as_received(0x80, 0xB1, {0x41, 0x42, 0x10}));
  EXPECT_EQ(c.got[2].event, TelegramFramer::Event::kNakByte);
  EXPECT_EQ(c.framer.counters().acks, 1U);
  EXPECT_EQ(c.framer.counters().naks, 1U);
}

TEST(TelegramFramer, SkipsAndCountsGarbageAroundTelegrams) {
  Collector c;
  c.feed(concat({{0x55, 0xAA, 0x00, 0xFF}, kStatusReply, {0x13, 0x37}}));
  ASSERT_EQ(c.telegrams().size(), 1U);
  EXPECT_EQ(c.framer.counters().garbage_bytes, 6U);
}

TEST(TelegramFramer, BytewiseFeedingGivesTheSameResult) {
  Collector whole;
  Collector bytewise;
  const Bytes stream = concat({kStatusReply, {0x99}, kStartContinuous});
  whole.feed(stream);
  for (std::uint8_t b : stream) bytewise.feed({b});
  EXPECT_EQ(whole.got, bytewise.got);
  EXPECT_EQ(whole.telegrams().size(), 2U);
}

TEST(TelegramFramer, RejectsBadCrcAndRecoversOnNextTelegram) {
  Collector c;
  Bytes bad = kStatusReply;
  bad[5] ^= 0x04;
  c.feed(concat({bad, kStartContinuous}));
  ASSERT_EQ(c.telegrams().size(), 1U);
  EXPECT_EQ(c.telegrams()[0], as_received(0x00, 0x20, {0x24}));
  EXPECT_EQ(c.framer.counters().bad_crc, 1U);
  EXPECT_GE(c.framer.counters().resyncs, 1U);
}

TEST(TelegramFramer, RejectsLengthOverLimitAndZero) {
  Collector c;
  // 0x032D = 813 > 812, then a zero length.
  c.feed(concat({{kStx, 0x80, 0x2D, 0x03}, {kStx, 0x80, 0x00, 0x00}, kStatusReply}));
  EXPECT_EQ(c.framer.counters().bad_length, 2U);
  ASSERT_EQ(c.telegrams().size(), 1U);
  EXPECT_EQ(c.telegrams()[0].command, 0xB1);
}

TEST(TelegramFramer, RejectsUnknownAddress) {
  Collector c;
  c.feed(concat({{kStx, 0x42}, kStatusReply}));
  EXPECT_EQ(c.framer.counters().bad_address, 1U);
  EXPECT_EQ(c.telegrams().size(), 1U);
}

TEST(TelegramFramer, FindsTelegramsThatStartInsideATruncatedOne) {
  // The first telegram is cut after 6 bytes; others follow at once, so their
  // bytes are first taken as the rest of the broken frame (it claims 41).
  const Bytes big = encode(kLmsToHost, 0xB0, Bytes(40, 0x11));
  const Bytes cut(big.begin(), big.begin() + 6);
  Collector streaming;
  streaming.feed(concat({cut, kStatusReply, kStartContinuous, kStatusReply, kStartContinuous, kStatusReply}));
  ASSERT_EQ(streaming.telegrams().size(), 5U) << "found once the claimed length fails its CRC";
  EXPECT_EQ(streaming.telegrams()[0].command, 0xB1);
  EXPECT_EQ(streaming.framer.counters().bad_crc, 1U);

  // If the stream stops instead, the driver's inter-byte timeout flushes.
  Collector stalled;
  stalled.feed(concat({cut, kStatusReply, kStartContinuous}));
  EXPECT_TRUE(stalled.telegrams().empty());
  stalled.flush();
  ASSERT_EQ(stalled.telegrams().size(), 2U);
  EXPECT_EQ(stalled.telegrams()[1].command, 0x20);
  EXPECT_EQ(stalled.framer.counters().truncated, 1U);
}

TEST(TelegramFramer, FlushAbandonsPartialFrameAsTruncated) {
  Collector c;
  c.feed(Bytes(kStatusReply.begin(), kStatusReply.begin() + 5));
  EXPECT_TRUE(c.framer.mid_frame());
  c.flush();
  EXPECT_FALSE(c.framer.mid_frame());
  EXPECT_EQ(c.framer.counters().truncated, 1U);
  c.feed(kStatusReply);
  EXPECT_EQ(c.telegrams().size(), 1U);
}

TEST(TelegramFramer, LargestTelegramPassesAndLengthIsExact) {
  Collector c;
  const Bytes data(kMaxPayload - 1, 0x5A);
  const Bytes t = encode(kLmsToHost, 0xB0, data);
  ASSERT_EQ(t.size(), kMaxTelegramBytes);
  c.feed(t);
  ASSERT_EQ(c.telegrams().size(), 1U);
  EXPECT_EQ(c.telegrams()[0].data, data);
}

// Random telegrams between random garbage: every telegram is found, in
// order, and nothing else is delivered.
TEST(TelegramFramer, RecoversEveryTelegramFromRandomGarbage) {
  std::mt19937 rng(12345);
  std::uniform_int_distribution<int> byte(0, 255);
  std::uniform_int_distribution<int> len(0, 120);
  Collector c;
  std::vector<Received> sent;
  Bytes stream;
  for (int i = 0; i < 400; ++i) {
    const int garbage = len(rng) / 4;
    for (int g = 0; g < garbage; ++g) stream.push_back(static_cast<std::uint8_t>(byte(rng)));
    Bytes data(static_cast<std::size_t>(len(rng)));
    for (auto& d : data) d = static_cast<std::uint8_t>(byte(rng));
    const auto command = static_cast<std::uint8_t>(0xA0 + i % 32);
    const Bytes t = encode(kLmsToHost, command, data);
    stream.insert(stream.end(), t.begin(), t.end());
    sent.push_back(as_received(kLmsToHost, command, data));
  }
  c.feed(stream);
  EXPECT_EQ(c.telegrams(), sent);
}

// Bit errors: a corrupted telegram is never delivered, and the stream is
// back at the next intact telegram.
TEST(TelegramFramer, NeverDeliversCorruptedTelegram) {
  std::mt19937 rng(777);
  std::uniform_int_distribution<int> byte(0, 255);
  std::bernoulli_distribution flip(1e-3);
  std::vector<Bytes> originals;
  Bytes stream;
  std::vector<bool> intact;
  for (int i = 0; i < 500; ++i) {
    Bytes data(200);
    for (auto& d : data) d = static_cast<std::uint8_t>(byte(rng));
    Bytes t = encode(kLmsToHost, 0xB0, data);
    bool clean = true;
    for (auto& b : t) {
      for (int bit = 0; bit < 8; ++bit) {
        if (flip(rng)) {
          b ^= static_cast<std::uint8_t>(1U << bit);
          clean = false;
        }
      }
    }
    originals.push_back(data);
    intact.push_back(clean);
    stream.insert(stream.end(), t.begin(), t.end());
  }
  Collector c;
  c.feed(stream);
  const auto got = c.telegrams();
  std::size_t next = 0;
  for (const Received& r : got) {
    // Each delivered telegram is the next intact original, in order.
    while (next < originals.size() && !(intact[next] && originals[next] == r.data)) {
      EXPECT_FALSE(intact[next]) << "intact telegram " << next << " was lost";
      ++next;
    }
    ASSERT_LT(next, originals.size()) << "delivered a telegram that was never sent intact";
    ++next;
  }
  const auto clean_count = static_cast<std::size_t>(std::count(intact.begin(), intact.end(), true));
  EXPECT_EQ(got.size(), clean_count);
  EXPECT_LT(clean_count, originals.size());  // the test did corrupt something
  EXPECT_GT(c.framer.counters().resyncs, 0U);
}

}  // namespace
}  // namespace nbvscout::sick
