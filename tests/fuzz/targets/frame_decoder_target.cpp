#include "tests/fuzz/targets/frame_decoder_target.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <memory>

#include "offboard_link/ack.hpp"
#include "offboard_link/command.hpp"
#include "offboard_link/command_clamp.hpp"
#include "offboard_link/frame_codec.hpp"
#include "offboard_link/frame_parser.hpp"
#include "offboard_link/hello.hpp"
#include "offboard_link/link_client.hpp"
#include "offboard_link/local_model.hpp"
#include "offboard_link/raw_scan.hpp"
#include "offboard_link/status.hpp"

namespace nbvscout::fuzz {

namespace {

using link::CodecStatus;
using link::MessageType;
using Bytes = std::vector<std::uint8_t>;

link::LinkKey fuzz_key() {
  std::array<std::uint8_t, link::LinkKey::kBytes> b{};
  for (std::size_t i = 0; i < b.size(); ++i) b[i] = static_cast<std::uint8_t>(0xA5U ^ i);
  return link::LinkKey(b);
}

link::SessionContext fuzz_context() {
  link::SessionContext c;
  c.robot_nonce.fill(0x01);
  c.base_nonce.fill(0x02);
  return c;
}

// Decodes `payload` as `type`; if accepted, re-encodes into `out`. Returns
// the decode status and sets `size` to the re-encoded length.
CodecStatus decode_and_reencode(std::uint8_t type, std::span<const std::uint8_t> payload, Bytes& out,
                                std::size_t& size) {
  out.assign(link::kMaxPayloadBytes, 0);
  size = 0;
  link::EncodeResult e;
  CodecStatus s = CodecStatus::kBadEnum;
  switch (static_cast<MessageType>(type)) {
    case MessageType::kHello: {
      link::Hello v;
      s = link::decode_hello(payload, v);
      if (s == CodecStatus::kOk) e = link::encode_hello(v, out);
      break;
    }
    case MessageType::kLocalModel: {
      auto v = std::make_unique<link::LocalModel>();
      s = link::decode_local_model(payload, *v);
      if (s == CodecStatus::kOk) e = link::encode_local_model(*v, out);
      break;
    }
    case MessageType::kRawScan: {
      auto v = std::make_unique<link::RawScan>();
      s = link::decode_raw_scan(payload, *v);
      if (s == CodecStatus::kOk) e = link::encode_raw_scan(*v, out);
      break;
    }
    case MessageType::kCommand: {
      link::Command v;
      s = link::decode_command(payload, v);
      if (s == CodecStatus::kOk) e = link::encode_command(v, out);
      break;
    }
    case MessageType::kStatus: {
      link::Status v;
      s = link::decode_status(payload, v);
      if (s == CodecStatus::kOk) e = link::encode_status(v, out);
      break;
    }
    case MessageType::kAck: {
      link::Ack v;
      s = link::decode_ack(payload, v);
      if (s == CodecStatus::kOk) e = link::encode_ack(v, out);
      break;
    }
  }
  if (s == CodecStatus::kOk) size = e.status == CodecStatus::kOk ? e.size : SIZE_MAX;
  return s;
}

Bytes seal(MessageType type, std::uint32_t seq, std::span<const std::uint8_t> payload, link::Direction d,
           const link::SessionContext& ctx) {
  Bytes f(link::kMaxFrameBytes);
  std::copy(payload.begin(), payload.end(), f.begin() + link::kHeaderBytes);
  f.resize(link::FrameCodec(fuzz_key()).seal(d, ctx, type, seq, payload.size(), f));
  return f;
}

// Mode 0: a raw stream.
int stream(std::span<const std::uint8_t> data) {
  if (data.empty()) return 0;
  const std::size_t step = 1 + data[0] % 64U;
  const link::FrameCodec codec(fuzz_key());
  link::FrameParser parser;
  Bytes out;
  int failed = 0;
  const auto on_frame = [&](const link::FrameHeader& h, std::span<const std::uint8_t> f) {
    if (f.size() != h.frame_bytes()) failed = 10;
    (void)codec.verify(link::Direction::kBaseToRobot, fuzz_context(), f);
    std::size_t size = 0;
    (void)decode_and_reencode(h.type, f.subspan(link::kHeaderBytes, h.payload_length), out, size);
  };
  for (std::size_t pos = 1; pos < data.size() && !parser.broken(); pos += step) {
    (void)parser.feed(data.subspan(pos, std::min(step, data.size() - pos)), on_frame);
  }
  return failed;
}

// Mode 1: a payload decoded directly must re-encode to itself.
int payload_round_trip(std::span<const std::uint8_t> data) {
  if (data.empty()) return 0;
  const std::span<const std::uint8_t> payload = data.subspan(1);
  Bytes out;
  std::size_t size = 0;
  if (decode_and_reencode(data[0], payload, out, size) != CodecStatus::kOk) return 0;
  if (size == SIZE_MAX) return 20;  // accepted but cannot be encoded again
  if (size != payload.size() || !std::equal(payload.begin(), payload.end(), out.begin())) return 21;
  return 0;
}

// Mode 2: sealed frames verify, and no single changed byte does.
int sealed_frame(std::span<const std::uint8_t> data) {
  if (data.size() < 2) return 0;
  const auto payload = data.subspan(2, std::min(data.size() - 2, link::kMaxPayloadBytes));
  const link::SessionContext ctx = fuzz_context();
  const Bytes f = seal(static_cast<MessageType>(data[0]), data[1], payload, link::Direction::kRobotToBase, ctx);
  if (f.size() != link::kHeaderBytes + payload.size() + link::kTagBytes) return 30;
  const link::FrameCodec codec(fuzz_key());
  link::FrameParser parser;
  int frames = 0;
  int failed = 0;
  const auto on_frame = [&](const link::FrameHeader& h, std::span<const std::uint8_t> frame) {
    ++frames;
    if (h.type != data[0] || h.sequence != data[1] || h.payload_length != payload.size()) failed = 31;
    if (!codec.verify(link::Direction::kRobotToBase, ctx, frame)) failed = 32;
    if (codec.verify(link::Direction::kBaseToRobot, ctx, frame)) failed = 33;
  };
  const std::size_t split = data[1] % (f.size() + 1);
  if (parser.feed(std::span<const std::uint8_t>(f).first(split), on_frame) != link::HeaderStatus::kOk ||
      parser.feed(std::span<const std::uint8_t>(f).subspan(split), on_frame) != link::HeaderStatus::kOk) {
    return 34;
  }
  if (failed != 0) return failed;
  if (frames != 1) return 35;
  Bytes g = f;
  const std::size_t at = (static_cast<std::size_t>(data[1]) * 131U + payload.size()) % g.size();
  g[at] = static_cast<std::uint8_t>(g[at] ^ (1U + data[0] % 255U));
  if (codec.verify(link::Direction::kRobotToBase, ctx, g)) return 36;
  return 0;
}

bool within(double v, double cap) { return std::isfinite(v) && v >= 0.0 && v <= cap * (1.0 + 1e-12); }

// Every command a LinkClient hands out must satisfy its limits.
int check_command(const link::LinkClient::ReceivedCommand& rc, const link::CommandLimits& lim) {
  const link::Command& c = rc.command;
  if (rc.clamp.outcome == link::ClampOutcome::kRejected) return 40;
  const double a2 = 2.0 * lim.max_accel_m_s2;
  switch (c.kind) {
    case link::CommandKind::kWaypointPath: {
      double px = 0.0;  // the client's status pose: the origin (no status set)
      double py = 0.0;
      double prev = 0.0;
      for (std::size_t i = 0; i < c.waypoint_count; ++i) {
        const double s = c.waypoints[i].speed_m_s;
        const double d = std::hypot(c.waypoints[i].x_m - px, c.waypoints[i].y_m - py);
        if (!within(s, lim.max_speed_m_s)) return 41;
        if (s * s > prev * prev + a2 * d + 1e-9) return 42;
        const double next = i + 1 < c.waypoint_count ? c.waypoints[i + 1].speed_m_s : 0.0;
        if (s * s > next * next + a2 * d + 1e-9) return 43;
        px = c.waypoints[i].x_m;
        py = c.waypoints[i].y_m;
        prev = s;
      }
      return 0;
    }
    case link::CommandKind::kRotate:
      if (!within(c.rate_rad_s, lim.max_turn_rate_rad_s) || c.rate_rad_s <= 0.0) return 44;
      if (c.angle_rad != 0.0 && c.rate_rad_s > std::sqrt(std::fabs(c.angle_rad) * lim.max_turn_accel_rad_s2) + 1e-9) {
        return 45;
      }
      if (std::fabs(c.angle_rad) > lim.max_rotate_angle_rad) return 46;
      return 0;
    case link::CommandKind::kView360:
      return within(c.rate_rad_s, lim.max_turn_rate_rad_s) && c.rate_rad_s > 0.0 ? 0 : 47;
    case link::CommandKind::kSetSpeedMode:
      return c.scans_per_s == 1 || c.scans_per_s == 5 || c.scans_per_s == 30 ? 0 : 48;
    case link::CommandKind::kSetBatch:
      return c.batch >= 1 && c.batch <= lim.max_batch ? 0 : 49;
    case link::CommandKind::kSetAveraging:
      return c.averaging >= 1 && c.averaging <= lim.max_averaging ? 0 : 50;
    case link::CommandKind::kStop:
    case link::CommandKind::kSetContinuous:
    case link::CommandKind::kRequestRawScan:
      return 0;
  }
  return 51;
}

// Mode 3: frames from an authenticated but arbitrary base.
int client_session(std::span<const std::uint8_t> data) {
  struct Rig {
    link::ResendRingStorage<8, 16384> storage;
    link::ResendRing ring{storage};
    link::LinkKey key = fuzz_key();
    link::LinkClient client{key, ring, 1};
  };
  auto rig = std::make_unique<Rig>();
  link::LinkClient& client = rig->client;
  const link::LinkClientConfig config{};
  if (client.configure(config) != link::ClientConfigError::kOk) return 60;
  link::TimePoint now{};
  client.on_connect_started(now);
  client.on_connected(now);
  link::FrameParser parser;
  link::Hello robot_hello;
  bool have_hello = false;
  (void)parser.feed(client.pending_tx(), [&](const link::FrameHeader& h, std::span<const std::uint8_t> f) {
    have_hello = link::decode_hello(f.subspan(link::kHeaderBytes, h.payload_length), robot_hello) == CodecStatus::kOk;
  });
  client.consume_tx(client.pending_tx().size());
  if (!have_hello) return 61;
  link::SessionContext ctx;
  ctx.robot_nonce = robot_hello.nonce;
  ctx.base_nonce.fill(0x33);
  Bytes hello(24);
  (void)link::encode_hello(link::Hello{ctx.base_nonce, 2}, hello);
  client.on_bytes(seal(MessageType::kHello, 0, hello, link::Direction::kBaseToRobot, ctx), now);
  if (client.state() != link::LinkClient::State::kConnected) return 62;
  for (std::uint32_t i = 0; i < 3; ++i) {  // models in the ring, so that acks have something to remove
    link::LocalModel m;
    (void)client.submit_local_model(m);
  }
  // Records: type, sequence step (0 = replay the last), length, payload.
  std::uint32_t seq = 0;
  std::size_t pos = 0;
  while (pos + 3 <= data.size()) {
    const std::uint8_t type = data[pos];
    const std::uint8_t step = data[pos + 1];
    const std::size_t len = std::min<std::size_t>(data[pos + 2], data.size() - pos - 3);
    const auto payload = data.subspan(pos + 3, len);
    pos += 3 + len;
    seq += step % 4U;
    const Bytes f = seal(static_cast<MessageType>(type), seq, payload, link::Direction::kBaseToRobot, ctx);
    const std::size_t split = step % (f.size() + 1);
    client.on_bytes(std::span<const std::uint8_t>(f).first(split), now);
    client.on_bytes(std::span<const std::uint8_t>(f).subspan(split), now);
    now += std::chrono::milliseconds(step);
    client.tick(now);
    client.consume_tx(client.pending_tx().size());
    link::LinkClient::ReceivedCommand rc;
    while (client.pop_command(rc)) {
      if (const int failed = check_command(rc, config.limits); failed != 0) return failed;
    }
    if (client.close_pending()) break;
  }
  return 0;
}

}  // namespace

int frame_decoder_one_input(std::span<const std::uint8_t> data) {
  if (data.empty()) return 0;
  const std::span<const std::uint8_t> rest = data.subspan(1);
  switch (data[0] % 4U) {
    case 0:
      return stream(rest);
    case 1:
      return payload_round_trip(rest);
    case 2:
      return sealed_frame(rest);
    default:
      return client_session(rest);
  }
}

std::vector<std::vector<std::uint8_t>> frame_decoder_seeds() {
  std::vector<Bytes> seeds;
  Bytes payload(link::kMaxPayloadBytes);
  const auto add_payload_seeds = [&](MessageType type, std::size_t n) {
    const Bytes p(payload.begin(), payload.begin() + static_cast<std::ptrdiff_t>(n));
    Bytes s{1, static_cast<std::uint8_t>(type)};
    s.insert(s.end(), p.begin(), p.end());
    seeds.push_back(s);  // mode 1
    s[0] = 2;
    s.insert(s.begin() + 2, 7);
    seeds.push_back(s);  // mode 2
    const Bytes f = seal(type, 1, p, link::Direction::kBaseToRobot, fuzz_context());
    s = {0, 17};
    s.insert(s.end(), f.begin(), f.end());
    seeds.push_back(s);  // mode 0
    if (type == MessageType::kCommand || type == MessageType::kAck) {
      s = {3, static_cast<std::uint8_t>(type), 1, static_cast<std::uint8_t>(n)};
      s.insert(s.end(), p.begin(), p.end());
      seeds.push_back(s);  // mode 3
    }
  };
  link::LocalModel m;
  m.model_seq = 3;
  m.stamp_s = 12.5;
  m.odometry = core::Pose2{1.0, -2.0, 0.5};
  m.sensor = link::SensorParams{3.14, 0.05, 8.0, 1.0};
  m.view_stop = 2;
  const std::array<core::Point2f, 3> wall{core::Point2f{2.0F, -1.0F}, core::Point2f{2.0F, 1.0F},
                                          core::Point2f{-1.0F, 1.2F}};
  (void)m.add_polyline(wall);
  (void)m.add_apex(core::Point2f{0.5F, 0.5F});
  add_payload_seeds(MessageType::kLocalModel, link::encode_local_model(m, payload).size);
  auto raw = std::make_unique<link::RawScan>();
  raw->count = 10;
  raw->angle_increment = 0.01F;
  for (std::size_t i = 0; i < 10; ++i) raw->range[i] = 1.0F + 0.1F * static_cast<float>(i);
  add_payload_seeds(MessageType::kRawScan, link::encode_raw_scan(*raw, payload).size);
  link::Command c;
  c.kind = link::CommandKind::kWaypointPath;
  c.waypoint_count = 2;
  c.waypoints[0] = link::Waypoint{1.0, 0.0, 3.0};
  c.waypoints[1] = link::Waypoint{1.0, 0.1, 3.0};
  add_payload_seeds(MessageType::kCommand, link::encode_command(c, payload).size);
  c = link::Command{};
  c.kind = link::CommandKind::kRotate;
  c.angle_rad = 0.2;
  c.rate_rad_s = 5.0;
  add_payload_seeds(MessageType::kCommand, link::encode_command(c, payload).size);
  link::Status st;
  st.set(link::StatusCounter::kConnects, 4);
  add_payload_seeds(MessageType::kStatus, link::encode_status(st, payload).size);
  add_payload_seeds(MessageType::kAck,
                    link::encode_ack(link::Ack{MessageType::kLocalModel, 2, link::AckResult::kAccepted}, payload).size);
  add_payload_seeds(MessageType::kHello, link::encode_hello(link::Hello{}, payload).size);
  return seeds;
}

}  // namespace nbvscout::fuzz
