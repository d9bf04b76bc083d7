// The link state machines without sockets: a test plays the other side byte
// for byte with the shared key, so it can send what a correct peer never
// would (unknown types, wrong directions, bad payloads, replays) with valid
// tags, and check timers and backoff exactly.
#include <gtest/gtest.h>

#include <chrono>
#include <memory>
#include <vector>

#include "offboard_link/frame_codec.hpp"
#include "offboard_link/frame_parser.hpp"
#include "offboard_link/link_client.hpp"
#include "offboard_link/link_server.hpp"
#include "tests/offboard_link/link_test_support.hpp"

namespace nbvscout::link {
namespace {

using namespace std::chrono_literals;
using Bytes = std::vector<std::uint8_t>;

struct Frame {
  FrameHeader header;
  Bytes bytes;
  [[nodiscard]] std::span<const std::uint8_t> payload() const {
    return std::span<const std::uint8_t>(bytes).subspan(kHeaderBytes, header.payload_length);
  }
};

std::vector<Frame> parse_all(std::span<const std::uint8_t> stream) {
  FrameParser p;
  std::vector<Frame> out;
  EXPECT_EQ(p.feed(stream, [&](const FrameHeader& h, std::span<const std::uint8_t> f) {
              out.push_back(Frame{h, Bytes(f.begin(), f.end())});
            }),
            HeaderStatus::kOk);
  return out;
}

// The base, scripted.
class ScriptedBase {
 public:
  explicit ScriptedBase(const LinkKey& key) : codec_(key) { context_.base_nonce.fill(0x5A); }

  Bytes hello_reply(const Frame& robot_hello) {
    Hello h;
    EXPECT_EQ(decode_hello(robot_hello.payload(), h), CodecStatus::kOk);
    context_.robot_nonce = h.nonce;
    Bytes payload(24);
    EXPECT_EQ(encode_hello(Hello{context_.base_nonce, 1}, payload).status, CodecStatus::kOk);
    return seal(MessageType::kHello, 0, payload);
  }
  Bytes seal(MessageType type, std::uint32_t seq, const Bytes& payload) const {
    return seal_raw(static_cast<std::uint8_t>(type), seq, payload);
  }
  Bytes seal_raw(std::uint8_t type, std::uint32_t seq, const Bytes& payload) const {
    Bytes f(kMaxFrameBytes);
    std::copy(payload.begin(), payload.end(), f.begin() + kHeaderBytes);
    f.resize(codec_.seal(Direction::kBaseToRobot, context_, static_cast<MessageType>(type), seq, payload.size(), f));
    return f;
  }
  Bytes command(std::uint32_t seq, Command c) const {
    Bytes payload(kMaxPayloadBytes);
    const EncodeResult e = encode_command(c, payload);
    EXPECT_EQ(e.status, CodecStatus::kOk);
    payload.resize(e.size);
    return seal(MessageType::kCommand, seq, payload);
  }
  Bytes model_ack(std::uint32_t seq, std::uint64_t id) const {
    Bytes payload(16);
    const EncodeResult e = encode_ack(Ack{MessageType::kLocalModel, id, AckResult::kAccepted}, payload);
    payload.resize(e.size);
    return seal(MessageType::kAck, seq, payload);
  }
  [[nodiscard]] const SessionContext& context() const { return context_; }

 private:
  FrameCodec codec_;
  SessionContext context_;
};

class ClientProtocol : public ::testing::Test {
 protected:
  ClientProtocol() : ring_(storage_), client_(std::make_unique<LinkClient>(test::key_of(1), ring_, 7)) {
    EXPECT_EQ(client_->configure(config_), ClientConfigError::kOk);
  }

  // Connects and completes the handshake; returns the robot's Hello.
  Frame handshake() {
    EXPECT_TRUE(client_->wants_connect(now_));
    client_->on_connect_started(now_);
    client_->on_connected(now_);
    const std::vector<Frame> out = take_tx();
    EXPECT_EQ(out.size(), 1U);
    EXPECT_EQ(out[0].header.type, static_cast<std::uint8_t>(MessageType::kHello));
    EXPECT_EQ(out[0].header.sequence, 0U);
    const Bytes reply = base_.hello_reply(out[0]);
    client_->on_bytes(reply, now_);
    EXPECT_EQ(client_->state(), LinkClient::State::kConnected);
    return out[0];
  }
  std::vector<Frame> take_tx() {
    const Bytes bytes(client_->pending_tx().begin(), client_->pending_tx().end());
    client_->consume_tx(bytes.size());
    return parse_all(bytes);
  }
  void advance(Duration d) {
    now_ += d;
    client_->tick(now_);
  }

  LinkClientConfig config_{};
  ResendRingStorage<64, 65536> storage_;
  ResendRing ring_;
  std::unique_ptr<LinkClient> client_;
  ScriptedBase base_{test::key_of(1)};
  TimePoint now_ = TimePoint{} + 1h;
};

TEST_F(ClientProtocol, HandshakeThenStatusFramesCarryIncreasingSequences) {
  handshake();
  client_->set_status(test::sample_status());
  client_->tick(now_);
  std::vector<Frame> out = take_tx();
  ASSERT_EQ(out.size(), 1U);
  EXPECT_EQ(out[0].header.type, static_cast<std::uint8_t>(MessageType::kStatus));
  EXPECT_EQ(out[0].header.sequence, 1U);
  EXPECT_TRUE(FrameCodec(test::key_of(1)).verify(Direction::kRobotToBase, base_.context(), out[0].bytes));
  advance(config_.status_period);
  out = take_tx();
  ASSERT_EQ(out.size(), 1U);
  EXPECT_EQ(out[0].header.sequence, 2U);
}

TEST_F(ClientProtocol, ValidTagsButWrongContentAreCountedAndSurvived) {
  handshake();
  std::uint32_t seq = 1;
  EXPECT_EQ(client_->last_rejection(), "none");
  client_->on_bytes(base_.seal_raw(99, seq++, Bytes{1, 2, 3}), now_);                     // unknown type
  EXPECT_EQ(client_->last_rejection(), "frame has an unknown message type");
  client_->on_bytes(base_.seal(MessageType::kLocalModel, seq++, Bytes{1}), now_);         // robot-only type
  client_->on_bytes(base_.seal(MessageType::kHello, seq++, Bytes(24, 0)), now_);          // second Hello
  client_->on_bytes(base_.seal(MessageType::kCommand, seq++, Bytes{0x01, 0x09}), now_);   // unknown command kind
  client_->on_bytes(base_.seal(MessageType::kCommand, seq++, Bytes{0x01}), now_);         // truncated payload
  EXPECT_EQ(client_->last_rejection(), describe(CodecStatus::kTruncated));
  const auto& c = client_->counters();
  EXPECT_EQ(c.rejected_unknown_type, 1U);
  EXPECT_EQ(c.rejected_wrong_direction, 2U);
  EXPECT_EQ(c.rejected_bad_payload, 2U);
  EXPECT_EQ(client_->state(), LinkClient::State::kConnected);
  LinkClient::ReceivedCommand rc;
  EXPECT_FALSE(client_->pop_command(rc));
  Command stop;
  stop.command_id = 5;
  client_->on_bytes(base_.command(seq, stop), now_);
  ASSERT_TRUE(client_->pop_command(rc));
  EXPECT_EQ(rc.command.command_id, 5U);
  // The same frame again, and an older sequence: both replays.
  client_->on_bytes(base_.command(seq, stop), now_);
  client_->on_bytes(base_.command(seq - 1, stop), now_);
  EXPECT_EQ(c.rejected_old_sequence, 2U);
  EXPECT_FALSE(client_->pop_command(rc));
}

TEST_F(ClientProtocol, BadHandshakesDropTheConnection) {
  client_->on_connect_started(now_);
  client_->on_connected(now_);
  const std::vector<Frame> hello = take_tx();
  ScriptedBase impostor(test::key_of(3));
  client_->on_bytes(impostor.hello_reply(hello[0]), now_);
  EXPECT_EQ(client_->counters().handshake_failures, 1U);
  EXPECT_TRUE(client_->close_pending());
  EXPECT_EQ(client_->state(), LinkClient::State::kReconnecting);
  client_->on_closed();

  // A data frame before the base's Hello is a protocol error.
  advance(10s);
  ASSERT_TRUE(client_->wants_connect(now_));
  client_->on_connect_started(now_);
  client_->on_connected(now_);
  (void)take_tx();
  client_->on_bytes(base_.seal(MessageType::kAck, 1, Bytes{2, 1, 0}), now_);
  EXPECT_EQ(client_->counters().protocol_errors, 1U);
  EXPECT_TRUE(client_->close_pending());
}

TEST_F(ClientProtocol, TimeoutsAndBackoff) {
  // Connect timeout, then reconnect delays of 0.1, 0.2, 0.4 ... capped at 2 s.
  Duration expected = config_.backoff_initial;
  for (int attempt = 0; attempt < 7; ++attempt) {
    ASSERT_TRUE(client_->wants_connect(now_)) << attempt;
    client_->on_connect_started(now_);
    advance(config_.connect_timeout);
    ASSERT_TRUE(client_->close_pending());
    client_->on_closed();
    EXPECT_FALSE(client_->wants_connect(now_ + expected - 1ms)) << attempt;
    EXPECT_TRUE(client_->wants_connect(now_ + expected)) << attempt;
    now_ += expected;
    expected = std::min<Duration>(expected * 2, config_.backoff_max);
  }
  EXPECT_EQ(client_->counters().connect_timeouts, 7U);

  // Handshake timeout.
  client_->on_connect_started(now_);
  client_->on_connected(now_);
  advance(config_.handshake_timeout);
  EXPECT_TRUE(client_->close_pending());
  client_->on_closed();

  // A session resets the backoff; silence for rx_timeout drops it.
  now_ += config_.backoff_max;
  handshake();
  advance(config_.rx_timeout - 1ms);
  EXPECT_EQ(client_->state(), LinkClient::State::kConnected);
  advance(1ms);
  EXPECT_EQ(client_->counters().rx_timeouts, 1U);
  EXPECT_EQ(client_->counters().connection_losses, 1U);
  client_->on_closed();
  EXPECT_FALSE(client_->wants_connect(now_ + config_.backoff_initial - 1ms));
  EXPECT_TRUE(client_->wants_connect(now_ + config_.backoff_initial));
}

TEST_F(ClientProtocol, AcksRemoveOnlyWhatWasSentAndResendFollowsReconnect) {
  handshake();
  for (std::uint32_t i = 0; i < 5; ++i) {
    LocalModel m = test::sample_model(i);
    ASSERT_EQ(client_->submit_local_model(m), LinkClient::Submit::kQueued);
  }
  // An ack for models not yet sent removes nothing.
  client_->on_bytes(base_.model_ack(1, 5), now_);
  EXPECT_EQ(ring_.size(), 5U);
  client_->tick(now_);
  std::vector<Frame> out = take_tx();
  std::vector<std::uint32_t> seqs;
  for (const Frame& f : out) {
    if (f.header.type != static_cast<std::uint8_t>(MessageType::kLocalModel)) continue;
    LocalModel m;
    ASSERT_EQ(decode_local_model(f.payload(), m), CodecStatus::kOk);
    seqs.push_back(m.model_seq);
  }
  EXPECT_EQ(seqs, (std::vector<std::uint32_t>{1, 2, 3, 4, 5}));
  client_->on_bytes(base_.model_ack(2, 3), now_);
  EXPECT_EQ(ring_.size(), 2U);
  EXPECT_EQ(client_->counters().models_acked, 3U);

  // The link drops: after the next handshake models 4 and 5 go out again.
  client_->on_connection_lost(now_);
  advance(1s);
  handshake();
  client_->tick(now_);
  seqs.clear();
  for (const Frame& f : take_tx()) {
    if (f.header.type != static_cast<std::uint8_t>(MessageType::kLocalModel)) continue;
    LocalModel m;
    ASSERT_EQ(decode_local_model(f.payload(), m), CodecStatus::kOk);
    seqs.push_back(m.model_seq);
    EXPECT_EQ(f.header.sequence > 0, true);
  }
  EXPECT_EQ(seqs, (std::vector<std::uint32_t>{4, 5}));
  EXPECT_EQ(client_->counters().models_resent, 2U);
}

TEST_F(ClientProtocol, RejectsBadConfiguration) {
  ResendRingStorage<4, 8192> s;
  ResendRing r(s);
  LinkClient c(test::key_of(1), r, 1);
  EXPECT_FALSE(c.wants_connect(now_));  // unconfigured
  LinkClientConfig bad;
  bad.status_period = bad.rx_timeout;
  EXPECT_EQ(c.configure(bad), ClientConfigError::kStatusPeriod);
  bad = LinkClientConfig{};
  bad.backoff_initial = 5s;
  EXPECT_EQ(c.configure(bad), ClientConfigError::kBackoff);
  bad = LinkClientConfig{};
  bad.limits.max_speed_m_s = -1.0;
  EXPECT_EQ(c.configure(bad), ClientConfigError::kLimits);
  EXPECT_EQ(c.state(), LinkClient::State::kUnconfigured);
  EXPECT_EQ(c.configure(LinkClientConfig{}), ClientConfigError::kOk);
  EXPECT_EQ(c.configure(LinkClientConfig{}), ClientConfigError::kAlreadyConfigured);
  EXPECT_EQ(c.state(), LinkClient::State::kDisconnected);
}

// The base's side, with a scripted robot.
class ServerProtocol : public ::testing::Test {
 protected:
  explicit ServerProtocol(const LinkServerConfig& config = LinkServerConfig{}) : server_{key_, config, 0xBA5E} {}
  Bytes robot_frame(MessageType type, std::uint32_t seq, const Bytes& payload, const SessionContext& ctx,
                    const LinkKey& key) {
    Bytes f(kMaxFrameBytes);
    std::copy(payload.begin(), payload.end(), f.begin() + kHeaderBytes);
    f.resize(FrameCodec(key).seal(Direction::kRobotToBase, ctx, type, seq, payload.size(), f));
    return f;
  }
  // Sends the robot Hello and reads the base Hello; returns the session context.
  SessionContext open(LinkServer::ConnectionId id, std::uint64_t boot = 9) {
    server_.on_accepted(id, now_);
    Hello h;
    h.nonce.fill(static_cast<std::uint8_t>(id));
    h.boot_id = boot;
    Bytes payload(24);
    EXPECT_EQ(encode_hello(h, payload).status, CodecStatus::kOk);
    server_.on_bytes(id, robot_frame(MessageType::kHello, 0, payload, SessionContext{h.nonce, {}}, key_), now_);
    const std::vector<Frame> reply = parse_all(server_.pending_tx(id));
    server_.consume_tx(id, server_.pending_tx(id).size());
    EXPECT_EQ(reply.size(), 1U);
    Hello base;
    EXPECT_EQ(decode_hello(reply.at(0).payload(), base), CodecStatus::kOk);
    const SessionContext ctx{h.nonce, base.nonce};
    EXPECT_TRUE(FrameCodec(key_).verify(Direction::kBaseToRobot, ctx, reply.at(0).bytes));
    return ctx;
  }
  Bytes model_frame(std::uint32_t seq, std::uint32_t model_seq, const SessionContext& ctx) {
    LocalModel m = test::sample_model(model_seq);
    m.model_seq = model_seq;
    Bytes payload(kMaxPayloadBytes);
    const EncodeResult e = encode_local_model(m, payload);
    payload.resize(e.size);
    return robot_frame(MessageType::kLocalModel, seq, payload, ctx, key_);
  }

  // The model acks the server has queued on connection id (consumed).
  std::vector<std::uint64_t> model_acks(LinkServer::ConnectionId id, LinkServer& server) {
    std::vector<std::uint64_t> acked;
    for (const Frame& f : parse_all(server.pending_tx(id))) {
      Ack a;
      EXPECT_EQ(f.header.type, static_cast<std::uint8_t>(MessageType::kAck));
      EXPECT_EQ(decode_ack(f.payload(), a), CodecStatus::kOk);
      EXPECT_EQ(a.acked_type, MessageType::kLocalModel);
      acked.push_back(a.id);
    }
    server.consume_tx(id, server.pending_tx(id).size());
    return acked;
  }
  static LinkServerConfig deferred() {
    LinkServerConfig c;
    c.defer_model_acks = true;
    return c;
  }
  LinkKey key_ = test::key_of(1);
  LinkServer server_;
  TimePoint now_ = TimePoint{} + 1h;
};

TEST_F(ServerProtocol, DeliversInOrderDropsDuplicatesAndAcksCumulatively) {
  const SessionContext ctx = open(1);
  server_.on_bytes(1, model_frame(1, 1, ctx), now_);
  server_.on_bytes(1, model_frame(2, 2, ctx), now_);
  server_.on_bytes(1, model_frame(3, 2, ctx), now_);  // a resent model
  server_.on_bytes(1, model_frame(4, 1, ctx), now_);
  EXPECT_EQ(server_.counters().models_delivered, 2U);
  EXPECT_EQ(server_.counters().models_duplicate, 2U);
  std::vector<std::uint64_t> acked;
  for (const Frame& f : parse_all(server_.pending_tx(1))) {
    Ack a;
    ASSERT_EQ(decode_ack(f.payload(), a), CodecStatus::kOk);
    EXPECT_TRUE(FrameCodec(key_).verify(Direction::kBaseToRobot, ctx, f.bytes));
    acked.push_back(a.id);
  }
  EXPECT_EQ(acked, (std::vector<std::uint64_t>{1, 2, 2, 2}));
  ASSERT_TRUE(server_.pop_model().has_value());
  ASSERT_TRUE(server_.pop_model().has_value());
  EXPECT_FALSE(server_.pop_model().has_value());
}

TEST_F(ServerProtocol, RejectsForgeriesReplaysAndWrongTypes) {
  server_.on_accepted(1, now_);
  server_.on_bytes(1, model_frame(1, 1, SessionContext{}), now_);  // data before Hello
  EXPECT_EQ(server_.counters().protocol_errors, 1U);
  EXPECT_EQ(server_.take_closes(), (std::vector<LinkServer::ConnectionId>{1}));
  server_.on_closed(1);

  const SessionContext ctx = open(2);
  server_.on_bytes(2, robot_frame(MessageType::kCommand, 1, Bytes{1, 0}, ctx, key_), now_);
  EXPECT_EQ(server_.counters().rejected_wrong_direction, 1U);
  Bytes forged = model_frame(2, 1, ctx);
  forged[kHeaderBytes + 2] ^= 1U;
  server_.on_bytes(2, forged, now_);
  EXPECT_EQ(server_.counters().rejected_bad_tag, 1U);
  EXPECT_NE(server_.last_rejection().find("tag does not verify"), std::string_view::npos);
  server_.on_bytes(2, model_frame(2, 1, ctx), now_);
  server_.on_bytes(2, model_frame(2, 1, ctx), now_);  // same sequence again
  EXPECT_EQ(server_.counters().rejected_old_sequence, 1U);
  EXPECT_EQ(server_.counters().models_delivered, 1U);
  Bytes unknown = robot_frame(static_cast<MessageType>(42), 3, Bytes{1}, ctx, key_);
  server_.on_bytes(2, unknown, now_);
  EXPECT_EQ(server_.counters().rejected_unknown_type, 1U);
  EXPECT_TRUE(server_.robot_connected());

  // A robot Hello under the wrong key is refused.
  server_.on_accepted(3, now_);
  Hello h;
  Bytes payload(24);
  EXPECT_EQ(encode_hello(h, payload).status, CodecStatus::kOk);
  server_.on_bytes(3, robot_frame(MessageType::kHello, 0, payload, SessionContext{}, test::key_of(5)), now_);
  EXPECT_EQ(server_.counters().handshake_failures, 1U);
  EXPECT_EQ(server_.take_closes(), (std::vector<LinkServer::ConnectionId>{3}));
  EXPECT_TRUE(server_.pending_tx(3).empty());  // it got no Hello back
}

// issue 13: the base said nothing when it refused a robot (the reason only
// reached report.json at exit). Each connection's outcome is now an event
// the NBV process logs: authenticated (with the robot's boot), or refused
// with the reason: a wrong key, no Hello in time, a broken header.
TEST_F(ServerProtocol, EachConnectionIsAuthenticatedOrRefusedWithItsReason) {
  (void)open(1, 42);
  server_.on_accepted(2, now_);
  Hello h;
  h.nonce.fill(7);
  Bytes payload(24);
  ASSERT_EQ(encode_hello(h, payload).status, CodecStatus::kOk);
  server_.on_bytes(2, robot_frame(MessageType::kHello, 0, payload, SessionContext{h.nonce, {}}, test::key_of(5)), now_);
  server_.on_accepted(3, now_);
  server_.on_accepted(4, now_);
  server_.on_bytes(4, Bytes(kHeaderBytes, 0xEE), now_);
  now_ += LinkServerConfig{}.handshake_timeout;
  server_.tick(now_);
  const std::vector<LinkServer::SessionEvent> events = server_.take_session_events();
  ASSERT_EQ(events.size(), 4U);
  EXPECT_EQ(events[0].id, 1U);
  EXPECT_TRUE(events[0].authenticated);
  EXPECT_EQ(events[0].robot_boot_id, 42U);
  EXPECT_EQ(events[1].id, 2U);
  EXPECT_FALSE(events[1].authenticated);
  EXPECT_NE(events[1].reason.find("wrong key"), std::string::npos) << events[1].reason;
  EXPECT_EQ(events[2].id, 4U);
  EXPECT_FALSE(events[2].authenticated);
  EXPECT_FALSE(events[2].reason.empty());
  EXPECT_EQ(events[3].id, 3U);
  EXPECT_FALSE(events[3].authenticated);
  EXPECT_NE(events[3].reason.find("no Hello"), std::string::npos) << events[3].reason;
  EXPECT_TRUE(server_.take_session_events().empty()) << "each once";
}

TEST_F(ServerProtocol, NewSessionReplacesTheOldAndTimeoutsClose) {
  const SessionContext a = open(1);
  server_.on_bytes(1, model_frame(1, 1, a), now_);
  const SessionContext b = open(2);
  EXPECT_TRUE(server_.take_closes().empty());  // not before it authenticates a data frame
  server_.on_bytes(2, model_frame(1, 2, b), now_);
  EXPECT_EQ(server_.take_closes(), (std::vector<LinkServer::ConnectionId>{1}));
  server_.on_closed(1);
  EXPECT_EQ(server_.counters().models_delivered, 2U);
  now_ += LinkServerConfig{}.rx_timeout;
  server_.tick(now_);
  EXPECT_EQ(server_.take_closes(), (std::vector<LinkServer::ConnectionId>{2}));
  EXPECT_FALSE(server_.robot_connected());
  EXPECT_EQ(server_.counters().timeouts, 1U);
}

class DeferredAcks : public ServerProtocol {
 protected:
  DeferredAcks() : ServerProtocol(deferred()) {}
};

TEST_F(DeferredAcks, NoModelAckBeforeCommitThenCumulativeUpToTheCommit) {
  const SessionContext ctx = open(1, 7);
  server_.on_bytes(1, model_frame(1, 1, ctx), now_);
  server_.on_bytes(1, model_frame(2, 2, ctx), now_);
  server_.on_bytes(1, model_frame(3, 3, ctx), now_);
  EXPECT_TRUE(model_acks(1, server_).empty()) << "nothing is acked before the base commits";
  ASSERT_TRUE(server_.pop_model().has_value());
  ASSERT_TRUE(server_.pop_model().has_value());
  EXPECT_EQ(server_.robot_boot_id(), 7U);
  server_.commit_models(2);
  EXPECT_EQ(model_acks(1, server_), (std::vector<std::uint64_t>{2}));
  EXPECT_EQ(server_.committed_model_seq(), 2U);
  // A resend of a committed model is acked again; one delivered but not yet
  // committed is dropped and not acked.
  server_.on_bytes(1, model_frame(4, 2, ctx), now_);
  EXPECT_EQ(model_acks(1, server_), (std::vector<std::uint64_t>{2}));
  server_.on_bytes(1, model_frame(5, 3, ctx), now_);
  EXPECT_TRUE(model_acks(1, server_).empty());
  EXPECT_EQ(server_.counters().models_duplicate, 2U);
  ASSERT_TRUE(server_.pop_model().has_value());
  EXPECT_FALSE(server_.pop_model().has_value()) << "a duplicate is never delivered";
  server_.commit_models(99);  // beyond the last delivered: clamped to 3
  EXPECT_EQ(model_acks(1, server_), (std::vector<std::uint64_t>{3}));
  server_.commit_models(3);  // nothing new
  EXPECT_TRUE(model_acks(1, server_).empty());
}

TEST_F(DeferredAcks, CommitWithoutARobotAcksOnTheResendAfterReconnect) {
  const SessionContext a = open(1, 7);
  server_.on_bytes(1, model_frame(1, 1, a), now_);
  ASSERT_TRUE(server_.pop_model().has_value());
  server_.on_closed(1);
  server_.commit_models(1);
  const SessionContext b = open(2, 7);
  EXPECT_TRUE(model_acks(2, server_).empty());
  server_.on_bytes(2, model_frame(1, 1, b), now_);  // the robot resends what was never acked
  EXPECT_EQ(model_acks(2, server_), (std::vector<std::uint64_t>{1}));
  EXPECT_FALSE(server_.pop_model().has_value());
}

TEST_F(DeferredAcks, RestoreDropsAndAcksResendsOfJournaledModels) {
  server_.restore(7, 5);
  EXPECT_EQ(server_.robot_boot_id(), 7U);
  EXPECT_EQ(server_.last_model_seq(), 5U);
  const SessionContext ctx = open(1, 7);
  server_.on_bytes(1, model_frame(1, 4, ctx), now_);
  server_.on_bytes(1, model_frame(2, 5, ctx), now_);
  EXPECT_EQ(model_acks(1, server_), (std::vector<std::uint64_t>{5, 5}));
  EXPECT_EQ(server_.counters().models_duplicate, 2U);
  EXPECT_FALSE(server_.pop_model().has_value());
  server_.on_bytes(1, model_frame(3, 6, ctx), now_);
  EXPECT_EQ(server_.counters().model_gaps, 0U) << "6 follows the restored 5";
  EXPECT_TRUE(model_acks(1, server_).empty());
  const std::optional<LocalModel> m = server_.pop_model();
  ASSERT_TRUE(m.has_value());
  EXPECT_EQ(m->model_seq, 6U);
  server_.commit_models(6);
  EXPECT_EQ(model_acks(1, server_), (std::vector<std::uint64_t>{6}));
}

TEST_F(DeferredAcks, ANewRobotBootAfterRestoreRestartsTheNumbering) {
  server_.restore(7, 5);
  const SessionContext ctx = open(1, 8);  // the robot program restarted too
  server_.on_bytes(1, model_frame(1, 1, ctx), now_);
  EXPECT_EQ(server_.counters().models_duplicate, 0U);
  EXPECT_EQ(server_.last_model_seq(), 1U);
  EXPECT_EQ(server_.robot_boot_id(), 7U) << "nothing of the new boot popped yet";
  server_.commit_models(1);  // a commit for boot 7 does not ack boot 8's model
  EXPECT_TRUE(model_acks(1, server_).empty());
  const std::optional<LocalModel> m = server_.pop_model();
  ASSERT_TRUE(m.has_value());
  EXPECT_EQ(m->model_seq, 1U);
  EXPECT_EQ(server_.robot_boot_id(), 8U);
  server_.commit_models(1);
  EXPECT_EQ(model_acks(1, server_), (std::vector<std::uint64_t>{1}));
}

TEST_F(ServerProtocol, RestoreWithoutDeferAcksOnReceiptAsBefore) {
  server_.restore(7, 2);
  const SessionContext ctx = open(1, 7);
  server_.on_bytes(1, model_frame(1, 2, ctx), now_);
  server_.on_bytes(1, model_frame(2, 3, ctx), now_);
  EXPECT_EQ(model_acks(1, server_), (std::vector<std::uint64_t>{2, 3}));
  EXPECT_EQ(server_.counters().models_delivered, 1U);
}

}  // namespace
}  // namespace nbvscout::link
