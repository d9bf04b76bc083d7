// Frame sealing and verification (against libsodium's one-shot crypto_auth
// as the independent reference) and stream reassembly.
#include <gtest/gtest.h>
#include <sodium.h>

#include <cstring>
#include <string_view>
#include <vector>

#include "offboard_link/frame_codec.hpp"
#include "offboard_link/frame_parser.hpp"
#include "tests/offboard_link/link_test_support.hpp"

namespace nbvscout::link {
namespace {

using Bytes = std::vector<std::uint8_t>;

SessionContext context_of(std::uint8_t a, std::uint8_t b) {
  SessionContext c;
  c.robot_nonce.fill(a);
  c.base_nonce.fill(b);
  return c;
}

Bytes sealed(const FrameCodec& codec, Direction d, const SessionContext& ctx, MessageType t, std::uint32_t seq,
             const Bytes& payload) {
  Bytes f(kMaxFrameBytes);
  std::copy(payload.begin(), payload.end(), f.begin() + kHeaderBytes);
  const std::size_t n = codec.seal(d, ctx, t, seq, payload.size(), f);
  f.resize(n);
  return f;
}

TEST(FrameCodec, TagIsCryptoAuthOverContextAndFrame) {
  ASSERT_GE(sodium_init(), 0);
  const LinkKey key = test::key_of(1);
  const FrameCodec codec(key);
  const SessionContext ctx = context_of(0xA1, 0xB2);
  const Bytes payload{1, 2, 3, 4, 5};
  const Bytes f = sealed(codec, Direction::kRobotToBase, ctx, MessageType::kStatus, 7, payload);
  ASSERT_EQ(f.size(), kHeaderBytes + payload.size() + kTagBytes);

  const std::string_view domain = "nbvscout link v1";
  const std::size_t body = f.size() - kTagBytes;
  Bytes message(domain.size() + 1 + 2 * kNonceBytes + body);
  std::memcpy(message.data(), domain.data(), domain.size());
  message[domain.size()] = 0x52;  // 'R': robot to base
  std::memcpy(message.data() + domain.size() + 1, ctx.robot_nonce.data(), kNonceBytes);
  std::memcpy(message.data() + domain.size() + 1 + kNonceBytes, ctx.base_nonce.data(), kNonceBytes);
  std::memcpy(message.data() + domain.size() + 1 + 2 * kNonceBytes, f.data(), body);
  std::array<std::uint8_t, crypto_auth_BYTES> reference{};
  crypto_auth(reference.data(), message.data(), message.size(), key.bytes().data());
  EXPECT_TRUE(std::equal(reference.begin(), reference.end(), f.end() - kTagBytes));
  EXPECT_EQ(crypto_auth_verify(f.data() + f.size() - kTagBytes, message.data(), message.size(), key.bytes().data()), 0);
  EXPECT_TRUE(codec.verify(Direction::kRobotToBase, ctx, f));
}

TEST(FrameCodec, AnyChangedBitWrongKeyContextOrDirectionFails) {
  const FrameCodec codec(test::key_of(1));
  const SessionContext ctx = context_of(1, 2);
  const Bytes f = sealed(codec, Direction::kBaseToRobot, ctx, MessageType::kCommand, 3, Bytes{9, 8, 7});
  ASSERT_TRUE(codec.verify(Direction::kBaseToRobot, ctx, f));
  for (std::size_t i = 0; i < f.size(); ++i) {
    for (int bit = 0; bit < 8; bit += 3) {
      Bytes g = f;
      g[i] = static_cast<std::uint8_t>(g[i] ^ (1U << bit));
      EXPECT_FALSE(codec.verify(Direction::kBaseToRobot, ctx, g)) << i;
    }
  }
  EXPECT_FALSE(codec.verify(Direction::kRobotToBase, ctx, f));
  EXPECT_FALSE(codec.verify(Direction::kBaseToRobot, context_of(1, 3), f));
  EXPECT_FALSE(codec.verify(Direction::kBaseToRobot, context_of(0, 2), f));
  EXPECT_FALSE(FrameCodec(test::key_of(2)).verify(Direction::kBaseToRobot, ctx, f));
  EXPECT_FALSE(codec.verify(Direction::kBaseToRobot, ctx, std::span<const std::uint8_t>(f.data(), kTagBytes)));
}

TEST(FrameCodec, SealRefusesOversizePayloadOrBuffer) {
  const FrameCodec codec(test::key_of(1));
  Bytes f(kMaxFrameBytes + 10);
  EXPECT_EQ(codec.seal(Direction::kRobotToBase, {}, MessageType::kAck, 1, kMaxPayloadBytes + 1, f), 0U);
  Bytes small(kHeaderBytes + 4 + kTagBytes - 1);
  EXPECT_EQ(codec.seal(Direction::kRobotToBase, {}, MessageType::kAck, 1, 4, small), 0U);
}

TEST(FrameParser, ReassemblesFramesSplitAtEveryByte) {
  const FrameCodec codec(test::key_of(1));
  const SessionContext ctx = context_of(1, 2);
  Bytes stream;
  for (std::uint32_t seq = 1; seq <= 3; ++seq) {
    const Bytes f = sealed(codec, Direction::kRobotToBase, ctx, MessageType::kStatus, seq, Bytes(seq * 5, 0x55));
    stream.insert(stream.end(), f.begin(), f.end());
  }
  for (std::size_t split = 0; split <= stream.size(); ++split) {
    FrameParser parser;
    std::vector<std::uint32_t> seqs;
    const auto on_frame = [&](const FrameHeader& h, std::span<const std::uint8_t> frame) {
      EXPECT_EQ(frame.size(), h.frame_bytes());
      EXPECT_TRUE(codec.verify(Direction::kRobotToBase, ctx, frame));
      seqs.push_back(h.sequence);
    };
    EXPECT_EQ(parser.feed(std::span<const std::uint8_t>(stream.data(), split), on_frame), HeaderStatus::kOk);
    EXPECT_EQ(parser.feed(std::span<const std::uint8_t>(stream.data() + split, stream.size() - split), on_frame),
              HeaderStatus::kOk);
    EXPECT_EQ(seqs, (std::vector<std::uint32_t>{1, 2, 3})) << split;
    EXPECT_FALSE(parser.mid_frame());
  }
}

TEST(FrameParser, TruncatedFrameIsNeverDelivered) {
  const FrameCodec codec(test::key_of(1));
  const Bytes f = sealed(codec, Direction::kRobotToBase, {}, MessageType::kStatus, 1, Bytes(40, 1));
  for (std::size_t n = 0; n < f.size(); ++n) {
    FrameParser parser;
    int frames = 0;
    EXPECT_EQ(parser.feed(std::span<const std::uint8_t>(f.data(), n), [&](auto&&, auto&&) { ++frames; }),
              HeaderStatus::kOk);
    EXPECT_EQ(frames, 0);
    EXPECT_EQ(parser.mid_frame(), n > 0);
  }
}

TEST(FrameParser, BadHeaderBreaksTheStreamUntilReset) {
  const FrameCodec codec(test::key_of(1));
  const Bytes good = sealed(codec, Direction::kRobotToBase, {}, MessageType::kStatus, 1, Bytes(4, 1));
  Bytes bad = good;
  bad[2] = 9;  // version 9
  FrameParser parser;
  int frames = 0;
  const auto count = [&](auto&&, auto&&) { ++frames; };
  EXPECT_EQ(parser.feed(bad, count), HeaderStatus::kUnknownVersion);
  EXPECT_TRUE(parser.broken());
  EXPECT_EQ(parser.feed(good, count), HeaderStatus::kUnknownVersion);
  EXPECT_EQ(frames, 0);
  parser.reset();
  EXPECT_EQ(parser.feed(good, count), HeaderStatus::kOk);
  EXPECT_EQ(frames, 1);
  Bytes garbage(20, 0xEE);
  parser.reset();
  EXPECT_EQ(parser.feed(garbage, count), HeaderStatus::kBadMagic);
  Bytes huge = good;
  huge[8] = 0xFF;
  huge[9] = 0xFF;
  parser.reset();
  EXPECT_EQ(parser.feed(huge, count), HeaderStatus::kTooLong);
}

TEST(LinkKey, ParsesExactlySixtyFourHexDigits) {
  LinkKey k;
  const std::string hex(64, 'a');
  ASSERT_TRUE(k.parse_hex(hex + "\n"));
  EXPECT_EQ(k.bytes()[0], 0xAA);
  EXPECT_FALSE(k.parse_hex(hex.substr(1)));
  EXPECT_FALSE(k.parse_hex(hex + "a"));
  EXPECT_FALSE(k.parse_hex(std::string(63, 'a') + "g"));
  EXPECT_FALSE(k.parse_hex(std::string(32, 'a') + " " + std::string(31, 'a')));
  EXPECT_EQ(k.bytes()[31], 0xAA);  // unchanged by the failures
}

}  // namespace
}  // namespace nbvscout::link
