// Varints, zig-zag, the frame header and the payload codecs: hand-made
// byte layouts, a round trip of every message type, and bad input.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include "offboard_link/ack.hpp"
#include "offboard_link/byte_reader.hpp"
#include "offboard_link/byte_writer.hpp"
#include "offboard_link/command.hpp"
#include "offboard_link/hello.hpp"
#include "offboard_link/local_model.hpp"
#include "offboard_link/raw_scan.hpp"
#include "offboard_link/status.hpp"
#include "offboard_link/wire_format.hpp"
#include "tests/offboard_link/link_test_support.hpp"

namespace nbvscout::link {
namespace {

using Bytes = std::vector<std::uint8_t>;

Bytes varint_bytes_of(std::uint64_t v) {
  Bytes out(10);
  ByteWriter w(out);
  w.varint(v);
  out.resize(w.size());
  return out;
}

TEST(Varint, HandEncodings) {
  EXPECT_EQ(varint_bytes_of(0), (Bytes{0x00}));
  EXPECT_EQ(varint_bytes_of(1), (Bytes{0x01}));
  EXPECT_EQ(varint_bytes_of(127), (Bytes{0x7F}));
  EXPECT_EQ(varint_bytes_of(128), (Bytes{0x80, 0x01}));
  EXPECT_EQ(varint_bytes_of(300), (Bytes{0xAC, 0x02}));
  EXPECT_EQ(varint_bytes_of(UINT64_MAX).size(), 10U);
  EXPECT_EQ(varint_bytes_of(UINT64_MAX).back(), 0x01);
}

TEST(Varint, ZigZagMapsSmallMagnitudesToSmallCodes) {
  EXPECT_EQ(zigzag_encode(0), 0U);
  EXPECT_EQ(zigzag_encode(-1), 1U);
  EXPECT_EQ(zigzag_encode(1), 2U);
  EXPECT_EQ(zigzag_encode(-2), 3U);
  EXPECT_EQ(zigzag_encode(INT64_MAX), UINT64_MAX - 1);
  EXPECT_EQ(zigzag_encode(INT64_MIN), UINT64_MAX);
  for (const std::int64_t v : {std::int64_t{0}, std::int64_t{-1}, std::int64_t{63}, std::int64_t{-64},
                               std::int64_t{1000000}, INT64_MIN, INT64_MAX}) {
    EXPECT_EQ(zigzag_decode(zigzag_encode(v)), v);
  }
}

TEST(Varint, RejectsNonCanonicalOverlongAndTruncated) {
  const auto read = [](const Bytes& b) {
    ByteReader r(b);
    (void)r.varint();
    return std::pair{r.ok(), r.malformed()};
  };
  EXPECT_EQ(read({0x80, 0x00}), std::pair(false, true));  // 0 written in two bytes
  EXPECT_EQ(read({0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0x02}), std::pair(false, true));  // > 64 bits
  EXPECT_EQ(read(Bytes(11, 0x80)), std::pair(false, true));  // 11 bytes
  EXPECT_EQ(read({0x80}), std::pair(false, false));          // ends inside
  EXPECT_EQ(read({0xAC, 0x02}), std::pair(true, false));
}

TEST(FrameHeader, LayoutAndChecks) {
  std::array<std::uint8_t, kHeaderBytes> b{};
  write_header(FrameHeader{kVersion, 4, 0x01020304U, 0x0506}, b);
  EXPECT_EQ(b, (std::array<std::uint8_t, kHeaderBytes>{0x4E, 0x56, 2, 4, 0x04, 0x03, 0x02, 0x01, 0x06, 0x05}));
  FrameHeader h;
  EXPECT_EQ(read_header(b, h), HeaderStatus::kOk);
  EXPECT_EQ(h.sequence, 0x01020304U);
  EXPECT_EQ(h.payload_length, 0x0506);
  EXPECT_EQ(h.frame_bytes(), kHeaderBytes + 0x0506 + kTagBytes);
  auto bad = b;
  bad[0] = 0x4F;
  EXPECT_EQ(read_header(bad, h), HeaderStatus::kBadMagic);
  bad = b;
  bad[2] = 1;  // a peer from before the open sectors
  EXPECT_EQ(read_header(bad, h), HeaderStatus::kUnknownVersion);
  bad[2] = 3;
  EXPECT_EQ(read_header(bad, h), HeaderStatus::kUnknownVersion);
  bad = b;
  bad[9] = 0x18;  // 0x1806 > kMaxPayloadBytes
  EXPECT_EQ(read_header(bad, h), HeaderStatus::kTooLong);
}

TEST(FrameHeader, DirectionRules) {
  EXPECT_TRUE(allowed(Direction::kRobotToBase, MessageType::kLocalModel));
  EXPECT_FALSE(allowed(Direction::kBaseToRobot, MessageType::kLocalModel));
  EXPECT_TRUE(allowed(Direction::kBaseToRobot, MessageType::kCommand));
  EXPECT_FALSE(allowed(Direction::kRobotToBase, MessageType::kCommand));
  EXPECT_FALSE(known_type(0));
  EXPECT_FALSE(known_type(7));
}

TEST(LocalModelCodec, HandLayout) {
  LocalModel m;
  m.model_seq = 1;
  m.stamp_s = 1e-6;
  const std::array<core::Point2f, 2> line{core::Point2f{0.001F, -0.001F}, core::Point2f{0.129F, -0.001F}};
  ASSERT_TRUE(m.add_polyline(line));
  Bytes out(64);
  const EncodeResult e = encode_local_model(m, out);
  ASSERT_EQ(e.status, CodecStatus::kOk);
  out.resize(e.size);
  // seq | stamp | pose x y theta | alpha r R eta | view stop | 1 polyline | 2 vertices |
  // (+1, -1) mm | (+128, 0) mm | 0 apexes | 0 open sectors
  EXPECT_EQ(out, (Bytes{0x01, 0x01, 0, 0, 0, 0, 0, 0, 0, 0, 0x01, 0x02, 0x02, 0x01, 0x80, 0x02, 0x00, 0x00, 0x00}));
  // One open sector from -1e-5 rad, 3e-5 rad wide: zigzag -1, then 3.
  ASSERT_TRUE(m.add_open_sector(OpenSector{-1e-5F, 2e-5F}));
  out.assign(64, 0);
  const EncodeResult with = encode_local_model(m, out);
  ASSERT_EQ(with.status, CodecStatus::kOk);
  out.resize(with.size);
  EXPECT_EQ(out, (Bytes{0x01, 0x01, 0, 0, 0, 0, 0, 0, 0, 0, 0x01, 0x02, 0x02, 0x01, 0x80, 0x02, 0x00, 0x00, 0x01, 0x01,
                        0x03}));
}

// Open sectors are non-empty and in increasing bearing, on both sides of the link.
TEST(LocalModelCodec, OpenSectorsAreIncreasingAndDisjoint) {
  LocalModel m;
  EXPECT_FALSE(m.add_open_sector(OpenSector{0.5F, 0.5F}));
  EXPECT_FALSE(m.add_open_sector(OpenSector{0.5F, 0.4F}));
  ASSERT_TRUE(m.add_open_sector(OpenSector{0.1F, 0.2F}));
  EXPECT_FALSE(m.add_open_sector(OpenSector{0.15F, 0.3F}));  // overlaps the last
  ASSERT_TRUE(m.add_open_sector(OpenSector{0.2F, 0.3F}));     // touches it
  EXPECT_FALSE(m.add_open_sector(OpenSector{0.4F, 7.0F}));   // more than a turn
  EXPECT_FALSE(m.add_open_sector(OpenSector{0.4F, std::nanf("")}));
  Bytes out(64);
  LocalModel bad = m;
  bad.open_sectors[1] = OpenSector{0.0F, 0.3F};
  EXPECT_EQ(encode_local_model(bad, out).status, CodecStatus::kInconsistent);
  bad.open_sectors[1] = OpenSector{0.2F, 9000.0F};
  EXPECT_EQ(encode_local_model(bad, out).status, CodecStatus::kUnencodable);
  bad.open_sector_count = kMaxOpenSectors + 1;
  EXPECT_EQ(encode_local_model(bad, out).status, CodecStatus::kTooMany);
  // Decoded: a second sector that begins before the first ends.
  // ... 0 polylines | 0 apexes | 2 sectors: 0.1 rad + 0.1 rad, then 0.15 rad + 0.1 rad.
  Bytes b{0x01, 0x01, 0, 0, 0, 0, 0, 0, 0, 0, 0x00, 0x00, 0x02};
  const auto angle = [&b](std::uint64_t code) {
    Bytes v(10);
    ByteWriter w(v);
    w.varint(code);
    b.insert(b.end(), v.begin(), v.begin() + static_cast<std::ptrdiff_t>(w.size()));
  };
  angle(zigzag_encode(10000));
  angle(10000);
  angle(zigzag_encode(15000));
  angle(10000);
  LocalModel back;
  EXPECT_EQ(decode_local_model(b, back), CodecStatus::kInconsistent);
  // A sector that ends 9000 rad on: no bearing, and beyond a float's step there.
  b.resize(13);
  b[12] = 0x01;
  angle(zigzag_encode(10000));
  angle(900000000);
  EXPECT_EQ(decode_local_model(b, back), CodecStatus::kInconsistent);
  // 65 sectors: over kMaxOpenSectors.
  const Bytes many{0x01, 0x01, 0, 0, 0, 0, 0, 0, 0, 0, 0x00, 0x00, 0x41};
  EXPECT_EQ(decode_local_model(many, back), CodecStatus::kTooMany);
}

TEST(LocalModelCodec, RoundTripAndEveryTruncation) {
  const LocalModel m = test::sample_model(17);
  Bytes out(kMaxPayloadBytes);
  const EncodeResult e = encode_local_model(m, out);
  ASSERT_EQ(e.status, CodecStatus::kOk);
  out.resize(e.size);
  LocalModel back;
  ASSERT_EQ(decode_local_model(out, back), CodecStatus::kOk);
  test::expect_same_model(m, back);
  for (std::size_t n = 0; n < out.size(); ++n) {
    LocalModel partial;
    EXPECT_NE(decode_local_model(std::span<const std::uint8_t>(out.data(), n), partial), CodecStatus::kOk) << n;
  }
  Bytes longer = out;
  longer.push_back(0);
  EXPECT_EQ(decode_local_model(longer, back), CodecStatus::kTrailingBytes);
}

TEST(LocalModelCodec, WorstCaseFitsThePayloadLimit) {
  EXPECT_LE(max_local_model_bytes(), kMaxPayloadBytes);
  LocalModel m;
  m.model_seq = UINT32_MAX;
  m.stamp_s = 1.9e9;
  m.odometry = core::Pose2{-0.9e6, 0.9e6, -9999.0};
  m.sensor = SensorParams{9999.0, 999.0, 999.0, 9999.0};
  m.view_stop = kMaxViewStop;
  std::array<core::Point2f, 2> zigzag{core::Point2f{-1000.0F, 1000.0F}, core::Point2f{1000.0F, -1000.0F}};
  while (m.add_polyline(zigzag)) {
  }
  while (m.add_apex(m.apex_count % 2 ? core::Point2f{1000.0F, 1000.0F} : core::Point2f{-1000.0F, -1000.0F})) {
  }
  for (float b = -6.2F; m.add_open_sector(OpenSector{b, b + 0.09F}); b += 0.19F) {
  }
  ASSERT_EQ(m.open_sector_count, kMaxOpenSectors);
  Bytes out(kMaxPayloadBytes);
  const EncodeResult e = encode_local_model(m, out);
  ASSERT_EQ(e.status, CodecStatus::kOk);
  EXPECT_LE(e.size, max_local_model_bytes());
  LocalModel back;
  out.resize(e.size);
  ASSERT_EQ(decode_local_model(out, back), CodecStatus::kOk);
  test::expect_same_model(m, back);
}

TEST(LocalModelCodec, RefusesWhatItCannotCarry) {
  Bytes out(kMaxPayloadBytes);
  LocalModel m = test::sample_model(1);
  m.vertices[0].x = std::nanf("");
  EXPECT_EQ(encode_local_model(m, out).status, CodecStatus::kUnencodable);
  m = test::sample_model(1);
  m.vertices[1].y = 1000.5F;  // beyond the 1000 m sensor-frame bound
  EXPECT_EQ(encode_local_model(m, out).status, CodecStatus::kUnencodable);
  m = test::sample_model(1);
  m.stamp_s = -1.0;
  EXPECT_EQ(encode_local_model(m, out).status, CodecStatus::kUnencodable);
  m = test::sample_model(1);
  m.vertex_count = static_cast<std::uint16_t>(m.vertex_count + 1);
  EXPECT_EQ(encode_local_model(m, out).status, CodecStatus::kInconsistent);
  m = test::sample_model(1);
  EXPECT_EQ(encode_local_model(m, std::span<std::uint8_t>(out.data(), 10)).status, CodecStatus::kBufferTooSmall);
  const std::array<core::Point2f, 1> lone{core::Point2f{1.0F, 1.0F}};
  EXPECT_FALSE(m.add_polyline(lone));
}

TEST(LocalModelCodec, DecoderRejectsCountsBeyondCapacityAndBadDeltas) {
  // seq, stamp, pose, sensor, view stop, then 201 polylines: over kMaxPolylines.
  Bytes b{0x01, 0x01, 0, 0, 0, 0, 0, 0, 0, 0, 0xC9, 0x01};
  LocalModel m;
  EXPECT_EQ(decode_local_model(b, m), CodecStatus::kTooMany);
  // One polyline of one vertex: a polyline needs two.
  b = {0x01, 0x01, 0, 0, 0, 0, 0, 0, 0, 0, 0x01, 0x01, 0x00, 0x00, 0x00};
  EXPECT_EQ(decode_local_model(b, m), CodecStatus::kInconsistent);
  // A vertex delta of +2^40 mm: far beyond the bound.
  b = {0x01, 0x01, 0, 0, 0, 0, 0, 0, 0, 0, 0x01, 0x02, 0x80, 0x80, 0x80, 0x80, 0x80, 0x40, 0x00, 0x00, 0x00, 0x00};
  EXPECT_EQ(decode_local_model(b, m), CodecStatus::kOutOfRange);
}

TEST(LocalModelCodec, ViewStopIsOneByteAfterTheSensorAndAtMostFour) {
  LocalModel m;
  Bytes out(64);
  for (std::uint8_t k = 0; k <= kMaxViewStop; ++k) {
    m.view_stop = k;
    const EncodeResult e = encode_local_model(m, out);
    ASSERT_EQ(e.status, CodecStatus::kOk);
    ASSERT_EQ(e.size, 13U);  // seq, stamp, 3 pose, 4 sensor, view stop, 0 polylines, 0 apexes, 0 open sectors
    EXPECT_EQ(out[9], k);
    LocalModel back;
    ASSERT_EQ(decode_local_model(std::span<const std::uint8_t>(out.data(), e.size), back), CodecStatus::kOk);
    EXPECT_EQ(back.view_stop, k);
  }
  m.view_stop = 5;
  EXPECT_EQ(encode_local_model(m, out).status, CodecStatus::kUnencodable);
  const Bytes five{0x01, 0x01, 0, 0, 0, 0, 0, 0, 0, 0x05, 0x00, 0x00};
  LocalModel back;
  EXPECT_EQ(decode_local_model(five, back), CodecStatus::kOutOfRange);
  const Bytes cut{0x01, 0x01, 0, 0, 0, 0, 0, 0, 0};
  EXPECT_EQ(decode_local_model(cut, back), CodecStatus::kTruncated);
}

TEST(RawScanCodec, RoundTrip) {
  const RawScan s = test::sample_raw_scan();
  Bytes out(kMaxPayloadBytes);
  const EncodeResult e = encode_raw_scan(s, out);
  ASSERT_EQ(e.status, CodecStatus::kOk);
  out.resize(e.size);
  RawScan back;
  ASSERT_EQ(decode_raw_scan(out, back), CodecStatus::kOk);
  EXPECT_EQ(back.angle_min, s.angle_min);
  EXPECT_EQ(back.angle_increment, s.angle_increment);
  ASSERT_EQ(back.count, s.count);
  for (std::size_t i = 0; i < s.count; ++i) {
    if (std::isnan(s.range[i])) {
      EXPECT_TRUE(std::isnan(back.range[i]));
    } else if (std::isinf(s.range[i])) {
      EXPECT_TRUE(std::isinf(back.range[i]) && back.range[i] > 0.0F) << i;
    } else {
      EXPECT_NEAR(back.range[i], s.range[i], 0.5e-3 + 1e-6);
    }
  }
  EXPECT_NEAR(back.odometry.theta, 0.5, 0.5e-5);
  // 181 smooth ranges: about one byte each instead of the LMS's two.
  EXPECT_LT(e.size, 181U + 32U);
}

TEST(StatusCodec, RoundTripKeepsUnknownCounters) {
  Status s = test::sample_status();
  s.set(StatusCounter::kConnects, 3);
  s.counter_count = 20;  // more counters than this build names
  s.counters[19] = 123456789;
  Bytes out(kMaxPayloadBytes);
  const EncodeResult e = encode_status(s, out);
  ASSERT_EQ(e.status, CodecStatus::kOk);
  out.resize(e.size);
  Status back;
  ASSERT_EQ(decode_status(out, back), CodecStatus::kOk);
  EXPECT_EQ(back.state, RobotState::kMoving);
  EXPECT_EQ(back.faults, fault::kLaserReconnecting);
  EXPECT_NEAR(back.speed_m_s, 0.2, 0.5e-3);
  EXPECT_NEAR(back.turn_rate_rad_s, -0.1, 0.5e-5);
  EXPECT_EQ(back.get(StatusCounter::kConnects), 3U);
  EXPECT_EQ(back.counter_count, 20);
  EXPECT_EQ(back.counters[19], 123456789U);
  Bytes bad_state = out;
  // Locate the state byte: after stamp, pose (3 varints) and two speeds.
  ByteReader r(out);
  for (int i = 0; i < 6; ++i) (void)r.varint();
  const std::size_t state_at = out.size() - r.remaining();
  bad_state[state_at] = 9;
  EXPECT_EQ(decode_status(bad_state, back), CodecStatus::kBadEnum);
}

TEST(CommandCodec, RoundTripOfEveryKind) {
  std::uint32_t id = 100;
  for (Command c : test::sample_commands()) {
    c.command_id = id++;
    Bytes out(kMaxPayloadBytes);
    const EncodeResult e = encode_command(c, out);
    ASSERT_EQ(e.status, CodecStatus::kOk) << describe(c.kind);
    out.resize(e.size);
    Command back;
    ASSERT_EQ(decode_command(out, back), CodecStatus::kOk) << describe(c.kind);
    test::expect_same_command(c, back);
    for (std::size_t n = 0; n < out.size(); ++n) {
      Command partial;
      EXPECT_NE(decode_command(std::span<const std::uint8_t>(out.data(), n), partial), CodecStatus::kOk);
    }
  }
}

TEST(CommandCodec, UnknownKindAndBadFields) {
  Command c;
  EXPECT_EQ(decode_command(Bytes{0x01, 0x09}, c), CodecStatus::kBadEnum);
  EXPECT_EQ(decode_command(Bytes{0x01, 0x07, 0x02}, c), CodecStatus::kOutOfRange);  // continuous = 2
  EXPECT_EQ(decode_command(Bytes{0x01, 0x01, 0x00}, c), CodecStatus::kTooMany);     // empty path
  EXPECT_EQ(decode_command(Bytes{0x01, 0x01, 0x21}, c), CodecStatus::kTooMany);     // 33 waypoints
  c.kind = CommandKind::kRotate;
  c.rate_rad_s = -1.0;
  Bytes out(64);
  EXPECT_EQ(encode_command(c, out).status, CodecStatus::kUnencodable);
}

TEST(AckAndHelloCodecs, RoundTripAndLayout) {
  Bytes out(32);
  EncodeResult e = encode_ack(Ack{MessageType::kLocalModel, 300, AckResult::kAccepted}, out);
  ASSERT_EQ(e.status, CodecStatus::kOk);
  out.resize(e.size);
  EXPECT_EQ(out, (Bytes{0x02, 0xAC, 0x02, 0x00}));
  Ack a;
  ASSERT_EQ(decode_ack(out, a), CodecStatus::kOk);
  EXPECT_EQ(a.id, 300U);
  EXPECT_EQ(decode_ack(Bytes{0x09, 0x01, 0x00}, a), CodecStatus::kBadEnum);
  EXPECT_EQ(decode_ack(Bytes{0x02, 0x01, 0x03}, a), CodecStatus::kBadEnum);

  Hello h;
  for (std::size_t i = 0; i < h.nonce.size(); ++i) h.nonce[i] = static_cast<std::uint8_t>(i);
  h.boot_id = 0x0102030405060708ULL;
  out.assign(32, 0);
  e = encode_hello(h, out);
  ASSERT_EQ(e.status, CodecStatus::kOk);
  EXPECT_EQ(e.size, 24U);
  EXPECT_EQ(out[16], 0x08);
  Hello back;
  ASSERT_EQ(decode_hello(std::span<const std::uint8_t>(out.data(), e.size), back), CodecStatus::kOk);
  EXPECT_EQ(back.nonce, h.nonce);
  EXPECT_EQ(back.boot_id, h.boot_id);
  EXPECT_EQ(decode_hello(std::span<const std::uint8_t>(out.data(), 23), back), CodecStatus::kTruncated);
}

}  // namespace
}  // namespace nbvscout::link
