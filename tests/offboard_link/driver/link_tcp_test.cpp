// The link end to end over real loopback TCP: every message type, clamping,
// forged / replayed / corrupted / truncated frames, link drops mid-burst, a
// crashing base, the ring-full policy, a wrong key and a robot restart.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <vector>

#include "offboard_link/frame_codec.hpp"
#include "tests/offboard_link/driver/link_rig.hpp"

namespace nbvscout::link {
namespace {

using test::LinkRig;
using test::RigOptions;
using test::TcpProxy;
using namespace std::chrono_literals;

std::vector<LocalModel> drain_models(LinkServer& s) {
  std::vector<LocalModel> out;
  while (std::optional<LocalModel> m = s.pop_model()) out.push_back(*m);
  return out;
}

std::vector<LinkClient::ReceivedCommand> drain_commands(LinkClient& c) {
  std::vector<LinkClient::ReceivedCommand> out;
  LinkClient::ReceivedCommand rc;
  while (c.pop_command(rc)) out.push_back(rc);
  return out;
}

Command stop_command() {
  Command c;
  c.kind = CommandKind::kStop;
  return c;
}

bool is_command_frame(const TcpProxy::Frame& f) {
  return f.size() > kHeaderBytes && f[3] == static_cast<std::uint8_t>(MessageType::kCommand);
}

TEST(LinkTcp, RoundTripOfEveryMessageType) {
  LinkRig rig;
  ASSERT_TRUE(rig.connect());
  rig.client().set_status(test::sample_status());
  std::vector<LocalModel> sent;
  for (std::uint32_t i = 0; i < 3; ++i) {
    LocalModel m = test::sample_model(i);
    ASSERT_EQ(rig.client().submit_local_model(m), LinkClient::Submit::kQueued);
    EXPECT_EQ(m.model_seq, i + 1);
    sent.push_back(m);
  }
  ASSERT_TRUE(rig.client().submit_raw_scan(test::sample_raw_scan()));
  ASSERT_TRUE(rig.run_until([&] { return rig.client().counters().models_acked == 3; }));
  const std::vector<LocalModel> got = drain_models(rig.server());
  ASSERT_EQ(got.size(), 3U);
  for (std::size_t i = 0; i < 3; ++i) test::expect_same_model(sent[i], got[i]);
  EXPECT_TRUE(rig.ring().empty());

  const std::optional<RawScan> raw = rig.server().pop_raw_scan();
  ASSERT_TRUE(raw.has_value());
  EXPECT_EQ(raw->count, 181);
  EXPECT_NEAR(raw->range[100], 2.0, 0.5e-3 + 1e-6);

  std::optional<Status> status;  // the first Status may predate set_status()
  ASSERT_TRUE(rig.run_until([&] {
    while (std::optional<Status> s = rig.server().pop_status()) status = s;
    return status && status->state == RobotState::kMoving;
  }));
  EXPECT_NEAR(status->odometry.x, 3.0, 0.5e-3);
  EXPECT_EQ(status->state, RobotState::kMoving);
  EXPECT_EQ(status->get(StatusCounter::kConnects), 1U);

  std::vector<Command> commands = test::sample_commands();
  std::vector<LinkClient::ReceivedCommand> received;
  for (Command& c : commands) {
    ASSERT_TRUE(rig.server().send_command(c));
    ASSERT_TRUE(rig.run_until([&] {
      for (const auto& rc : drain_commands(rig.client())) received.push_back(rc);
      return received.size() == c.command_id;
    }));
  }
  for (std::size_t i = 0; i < commands.size(); ++i) {
    test::expect_same_command(commands[i], received[i].command);
    EXPECT_EQ(received[i].clamp.outcome, ClampOutcome::kAccepted) << describe(commands[i].kind);
  }
  std::vector<Ack> acks;
  ASSERT_TRUE(rig.run_until([&] {
    while (std::optional<Ack> a = rig.server().pop_command_ack()) acks.push_back(*a);
    return acks.size() == commands.size();
  }));
  for (std::size_t i = 0; i < acks.size(); ++i) {
    EXPECT_EQ(acks[i].id, commands[i].command_id);
    EXPECT_EQ(acks[i].result, AckResult::kAccepted);
  }
  EXPECT_EQ(rig.client().counters().rejected_bad_tag, 0U);
  EXPECT_EQ(rig.server().counters().rejected_bad_tag, 0U);
}

TEST(LinkTcp, CommandBeyondTheLimitsIsClamped) {
  RigOptions o;
  o.client.limits.max_speed_m_s = 0.4;
  o.client.limits.max_turn_rate_rad_s = 1.0;
  LinkRig rig(o);
  ASSERT_TRUE(rig.connect());
  EXPECT_TRUE(rig.client().motion_timed_out(rig.now()));

  Command fast;
  fast.kind = CommandKind::kWaypointPath;
  fast.waypoint_count = 2;
  fast.waypoints[0] = Waypoint{10.0, 0.0, 5.0};  // far: only the speed limit binds
  fast.waypoints[1] = Waypoint{20.0, 0.0, 2.0};
  Command spin;
  spin.kind = CommandKind::kRotate;
  spin.angle_rad = 3.0;
  spin.rate_rad_s = 20.0;
  Command bad_mode;
  bad_mode.kind = CommandKind::kSetSpeedMode;
  bad_mode.scans_per_s = 7;
  ASSERT_TRUE(rig.server().send_command(fast));
  ASSERT_TRUE(rig.server().send_command(spin));
  ASSERT_TRUE(rig.server().send_command(bad_mode));

  std::vector<LinkClient::ReceivedCommand> got;
  std::vector<Ack> acks;
  ASSERT_TRUE(rig.run_until([&] {
    for (const auto& rc : drain_commands(rig.client())) got.push_back(rc);
    while (std::optional<Ack> a = rig.server().pop_command_ack()) acks.push_back(*a);
    return acks.size() == 3;
  }));
  ASSERT_EQ(got.size(), 2U);  // the rejected one never reaches the robot
  EXPECT_EQ(got[0].clamp.outcome, ClampOutcome::kClamped);
  EXPECT_DOUBLE_EQ(got[0].command.waypoints[0].speed_m_s, 0.4);
  EXPECT_DOUBLE_EQ(got[0].command.waypoints[1].speed_m_s, 0.4);
  EXPECT_DOUBLE_EQ(got[1].command.rate_rad_s, 1.0);
  EXPECT_EQ(acks[0].result, AckResult::kClamped);
  EXPECT_EQ(acks[1].result, AckResult::kClamped);
  EXPECT_EQ(acks[2].result, AckResult::kRejected);
  EXPECT_EQ(rig.client().counters().commands_clamped, 2U);
  EXPECT_EQ(rig.client().counters().commands_rejected, 1U);

  // The motion watchdog input: fresh after a valid motion command, stale after motion_timeout.
  ASSERT_TRUE(rig.client().last_motion_command().has_value());
  EXPECT_FALSE(rig.client().motion_timed_out(*rig.client().last_motion_command() + 500ms));
  EXPECT_TRUE(rig.client().motion_timed_out(*rig.client().last_motion_command() + 1500ms));
}

TEST(LinkTcp, CommandBurstBeyondTheQueueIsRejectedNotLost) {
  LinkRig rig;
  ASSERT_TRUE(rig.connect());
  const std::size_t n = LinkClient::kCommandQueue + 2;
  for (std::size_t i = 0; i < n; ++i) {
    Command c = stop_command();
    ASSERT_TRUE(rig.server().send_command(c));
  }
  std::vector<Ack> acks;
  ASSERT_TRUE(rig.run_until([&] {
    while (std::optional<Ack> a = rig.server().pop_command_ack()) acks.push_back(*a);
    return acks.size() == n;
  }));
  // Everything arrived in one read; the robot took what its queue holds and
  // told the base which ones it did not.
  EXPECT_EQ(drain_commands(rig.client()).size(), LinkClient::kCommandQueue);
  EXPECT_EQ(rig.client().counters().commands_dropped_queue_full, 2U);
  EXPECT_EQ(acks[n - 1].result, AckResult::kRejected);
  EXPECT_EQ(acks[0].result, AckResult::kAccepted);
}

TEST(LinkTcp, ForgedFramesNeverReachTheRobot) {
  LinkRig rig;
  ASSERT_TRUE(rig.connect());
  // A forger without the key, and a forger with the key but not this
  // connection's nonces (e.g. a recorded session), both seal a Stop.
  std::vector<std::uint8_t> payload(64);
  Command c = stop_command();
  c.command_id = 77;
  const EncodeResult e = encode_command(c, std::span<std::uint8_t>(payload));
  ASSERT_EQ(e.status, CodecStatus::kOk);
  for (const LinkKey& key : {test::key_of(9), test::key_of(1)}) {
    std::vector<std::uint8_t> frame(kMaxFrameBytes);
    std::copy(payload.begin(), payload.begin() + static_cast<std::ptrdiff_t>(e.size), frame.begin() + kHeaderBytes);
    frame.resize(FrameCodec(key).seal(Direction::kBaseToRobot, SessionContext{}, MessageType::kCommand, 1000,
                                      e.size, frame));
    rig.proxy().inject(Direction::kBaseToRobot, frame);
  }
  ASSERT_TRUE(rig.run_until([&] { return rig.client().counters().rejected_bad_tag == 2; }));
  for (int i = 0; i < 20; ++i) rig.step();
  EXPECT_TRUE(drain_commands(rig.client()).empty());
  EXPECT_FALSE(rig.client().last_motion_command().has_value());
  EXPECT_EQ(rig.client().state(), LinkClient::State::kConnected);  // and the real link carries on
  Command real = stop_command();
  ASSERT_TRUE(rig.server().send_command(real));
  ASSERT_TRUE(rig.run_until([&] { return !drain_commands(rig.client()).empty(); }));
}

TEST(LinkTcp, ForgedAndReplayedModelsNeverReachThePlanner) {
  LinkRig rig;
  ASSERT_TRUE(rig.connect());
  LocalModel m = test::sample_model(3);
  ASSERT_EQ(rig.client().submit_local_model(m), LinkClient::Submit::kQueued);
  std::vector<TcpProxy::Frame> to_base;
  rig.proxy().set_hook([&](Direction d, TcpProxy::Frame& f) {
    if (d == Direction::kRobotToBase && f[3] == static_cast<std::uint8_t>(MessageType::kLocalModel)) to_base.push_back(f);
    return true;
  });
  ASSERT_TRUE(rig.run_until([&] { return rig.ring().empty(); }));
  ASSERT_EQ(to_base.size(), 1U);
  ASSERT_TRUE(rig.server().pop_model().has_value());
  TcpProxy::Frame forged = to_base[0];
  forged[kHeaderBytes + 1] ^= 0x01U;  // a different scan time, same tag
  rig.proxy().inject(Direction::kRobotToBase, forged);
  rig.proxy().inject(Direction::kRobotToBase, to_base[0]);  // a replay
  ASSERT_TRUE(rig.run_until([&] {
    return rig.server().counters().rejected_bad_tag == 1 && rig.server().counters().rejected_old_sequence == 1;
  }));
  EXPECT_FALSE(rig.server().pop_model().has_value());
  EXPECT_EQ(rig.server().counters().models_delivered, 1U);
}

TEST(LinkTcp, ReplayedFramesAreRejected) {
  LinkRig rig;
  ASSERT_TRUE(rig.connect());
  Command c = stop_command();
  ASSERT_TRUE(rig.server().send_command(c));
  ASSERT_TRUE(rig.run_until([&] { return rig.client().counters().commands_accepted == 1; }));
  const auto& seen = rig.proxy().frames_to_robot();
  const auto it = std::find_if(seen.begin(), seen.end(), is_command_frame);
  ASSERT_NE(it, seen.end());
  const TcpProxy::Frame recorded = *it;
  (void)drain_commands(rig.client());

  // Same connection: a valid tag but an old sequence number.
  rig.proxy().inject(Direction::kBaseToRobot, recorded);
  ASSERT_TRUE(rig.run_until([&] { return rig.client().counters().rejected_old_sequence == 1; }));
  EXPECT_TRUE(drain_commands(rig.client()).empty());

  // A later connection: the old frame's tag covers the old nonces.
  rig.proxy().reset_all();
  ASSERT_TRUE(rig.run_until([&] { return rig.client().counters().connects == 2; }));
  ASSERT_TRUE(rig.connect());
  const std::uint64_t bad_tags = rig.client().counters().rejected_bad_tag;
  rig.proxy().inject(Direction::kBaseToRobot, recorded);
  ASSERT_TRUE(rig.run_until([&] { return rig.client().counters().rejected_bad_tag == bad_tags + 1; }));
  EXPECT_TRUE(drain_commands(rig.client()).empty());
  EXPECT_EQ(rig.client().counters().commands_accepted, 1U);
}

TEST(LinkTcp, CorruptedFramesAreRejectedAndSurvived) {
  LinkRig rig;
  ASSERT_TRUE(rig.connect());
  int corrupt_next = 1;  // 1: flip a payload bit, 2: break the magic
  rig.proxy().set_hook([&](Direction d, TcpProxy::Frame& f) {
    if (d != Direction::kBaseToRobot || !is_command_frame(f) || corrupt_next == 0) return true;
    if (corrupt_next == 1) f[kHeaderBytes] ^= 0x10U;
    if (corrupt_next == 2) f[0] = 'X';
    corrupt_next = 0;
    return true;
  });
  Command c = stop_command();
  ASSERT_TRUE(rig.server().send_command(c));
  ASSERT_TRUE(rig.run_until([&] { return rig.client().counters().rejected_bad_tag == 1; }));
  EXPECT_TRUE(drain_commands(rig.client()).empty());
  EXPECT_EQ(rig.client().state(), LinkClient::State::kConnected);
  ASSERT_TRUE(rig.server().send_command(c));  // the next one gets through
  ASSERT_TRUE(rig.run_until([&] { return rig.client().counters().commands_accepted == 1; }));

  corrupt_next = 2;  // a broken header: the stream cannot be trusted, so reconnect
  ASSERT_TRUE(rig.server().send_command(c));
  ASSERT_TRUE(rig.run_until([&] { return rig.client().counters().rejected_bad_header == 1; }));
  ASSERT_TRUE(rig.run_until([&] { return rig.client().counters().connects == 2; }));
  ASSERT_TRUE(rig.connect());
  ASSERT_TRUE(rig.server().send_command(c));
  ASSERT_TRUE(rig.run_until([&] { return rig.client().counters().commands_accepted == 2; }));

  // An unknown version also drops the connection, counted.
  TcpProxy::Frame other = rig.proxy().frames_to_robot().back();
  other[2] = kVersion + 1;
  rig.proxy().inject(Direction::kBaseToRobot, other);
  ASSERT_TRUE(rig.run_until([&] { return rig.client().counters().rejected_unknown_version == 1; }));
  ASSERT_TRUE(rig.run_until([&] { return rig.client().counters().connects == 3; }));
}

TEST(LinkTcp, TruncatedFrameIsNeverDelivered) {
  LinkRig rig;
  ASSERT_TRUE(rig.connect());
  bool truncate = true;
  rig.proxy().set_hook([&](Direction d, TcpProxy::Frame& f) {
    if (d == Direction::kBaseToRobot && truncate && is_command_frame(f)) {
      f.resize(f.size() / 2);
      truncate = false;
    }
    return true;
  });
  Command c = stop_command();
  ASSERT_TRUE(rig.server().send_command(c));
  for (int i = 0; i < 20; ++i) rig.step();
  EXPECT_TRUE(drain_commands(rig.client()).empty());
  rig.proxy().reset_all();  // the link dies with half a frame delivered
  ASSERT_TRUE(rig.run_until([&] { return rig.client().counters().connects == 2; }));
  ASSERT_TRUE(rig.connect());
  EXPECT_TRUE(drain_commands(rig.client()).empty());
  ASSERT_TRUE(rig.server().send_command(c));
  ASSERT_TRUE(rig.run_until([&] { return rig.client().counters().commands_accepted == 1; }));
}

// 30 models/s for 20 s. At 3 s the acks stop arriving for 1 s (the base has
// those models, the robot does not know), then the radio is gone for 10 s.
TEST(LinkTcp, LinkDropMidBurstLosesNothingAndDeliversNoDuplicate) {
  LinkRig rig;
  ASSERT_TRUE(rig.connect());
  const TimePoint start = rig.now();
  std::uint32_t submitted = 0;
  std::vector<LocalModel> delivered;
  TimePoint next = start;
  while (rig.now() - start < 20s) {
    const auto t = rig.now() - start;
    if (t >= 3s && t < 4s) {
      rig.proxy().set_mode(TcpProxy::Mode::kLoseToRobot);
    } else if (t >= 4s && t < 14s) {
      rig.proxy().set_mode(TcpProxy::Mode::kBlackhole);
    } else {
      rig.proxy().set_mode(TcpProxy::Mode::kForward);
    }
    if (rig.now() >= next) {
      LocalModel m = test::sample_model(submitted);
      ASSERT_EQ(rig.client().submit_local_model(m), LinkClient::Submit::kQueued);
      ++submitted;
      next += 33ms;
    }
    rig.step();
    for (const LocalModel& m : drain_models(rig.server())) delivered.push_back(m);
  }
  ASSERT_TRUE(rig.run_until([&] {
    for (const LocalModel& m : drain_models(rig.server())) delivered.push_back(m);
    return rig.ring().empty();
  }));
  ASSERT_EQ(delivered.size(), submitted);
  for (std::uint32_t i = 0; i < submitted; ++i) {
    ASSERT_EQ(delivered[i].model_seq, i + 1);
    EXPECT_NEAR(delivered[i].stamp_s, test::sample_model(i).stamp_s, 1e-6);
  }
  const auto& cc = rig.client().counters();
  const auto& sc = rig.server().counters();
  EXPECT_GT(cc.models_resent, 0U);
  EXPECT_GT(sc.models_duplicate, 0U);  // the ones whose acks were lost
  EXPECT_EQ(cc.models_dropped_ring_full, 0U);
  EXPECT_GE(cc.rx_timeouts, 1U);
  EXPECT_GE(cc.connects, 2U);
  EXPECT_EQ(sc.model_gaps, 0U);
  EXPECT_EQ(cc.models_acked, submitted);
}

TEST(LinkTcp, BaseCrashMidBurstLosesNothing) {
  RigOptions o;
  o.via_proxy = false;
  LinkRig rig(o);
  ASSERT_TRUE(rig.connect());
  std::vector<LocalModel> delivered;
  for (std::uint32_t i = 0; i < 200; ++i) {
    LocalModel m = test::sample_model(i);
    ASSERT_EQ(rig.client().submit_local_model(m), LinkClient::Submit::kQueued);
    rig.step(5ms);
    if (i == 100) rig.server_driver().abort_all();  // TCP reset from the base
    for (const LocalModel& d : drain_models(rig.server())) delivered.push_back(d);
  }
  ASSERT_TRUE(rig.run_until([&] {
    for (const LocalModel& d : drain_models(rig.server())) delivered.push_back(d);
    return rig.ring().empty();
  }));
  ASSERT_EQ(delivered.size(), 200U);
  for (std::uint32_t i = 0; i < 200; ++i) ASSERT_EQ(delivered[i].model_seq, i + 1);
  EXPECT_GE(rig.client().counters().connection_losses, 1U);
}

TEST(LinkTcp, RingFullKeepsTheOldestAndCountsTheNew) {
  RigOptions o;
  o.ring_records = 20;
  LinkRig rig(o);
  ASSERT_TRUE(rig.connect());
  rig.proxy().set_mode(TcpProxy::Mode::kBlackhole);
  std::vector<double> stamps;
  std::uint32_t queued = 0;
  std::uint32_t dropped = 0;
  for (std::uint32_t i = 0; i < 150; ++i) {  // 5 s at 30 scans/s
    LocalModel m = test::sample_model(i);
    const LinkClient::Submit s = rig.client().submit_local_model(m);
    if (s == LinkClient::Submit::kQueued) {
      ++queued;
      stamps.push_back(m.stamp_s);
    } else {
      EXPECT_EQ(s, LinkClient::Submit::kDroppedRingFull);
      ++dropped;
    }
    rig.step(33ms);
  }
  EXPECT_EQ(queued, 20U);
  EXPECT_EQ(dropped, 130U);
  EXPECT_EQ(rig.client().counters().models_dropped_ring_full, 130U);
  rig.proxy().set_mode(TcpProxy::Mode::kForward);
  std::vector<LocalModel> delivered;
  ASSERT_TRUE(rig.run_until([&] {
    for (const LocalModel& d : drain_models(rig.server())) delivered.push_back(d);
    return rig.ring().empty() && rig.client().state() == LinkClient::State::kConnected;
  }));
  ASSERT_EQ(delivered.size(), 20U);
  for (std::size_t i = 0; i < delivered.size(); ++i) {
    EXPECT_EQ(delivered[i].model_seq, i + 1);
    EXPECT_NEAR(delivered[i].stamp_s, stamps[i], 1e-6);  // the oldest twenty, in order
  }
  EXPECT_NEAR(delivered.back().stamp_s, test::sample_model(19).stamp_s, 1e-6);
  LocalModel after = test::sample_model(1000);
  ASSERT_EQ(rig.client().submit_local_model(after), LinkClient::Submit::kQueued);
  ASSERT_TRUE(rig.run_until([&] { return rig.server().last_model_seq() == 21; }));
}

TEST(LinkTcp, RobotWithTheWrongKeyIsRefused) {
  RigOptions o;
  o.robot_key = test::key_of(2);
  LinkRig rig(o);
  LocalModel m = test::sample_model(0);
  ASSERT_EQ(rig.client().submit_local_model(m), LinkClient::Submit::kQueued);
  for (int i = 0; i < 500; ++i) rig.step();
  EXPECT_GT(rig.server().counters().handshake_failures, 0U);
  EXPECT_FALSE(rig.server().robot_connected());
  EXPECT_EQ(rig.client().counters().connects, 0U);
  EXPECT_FALSE(rig.server().pop_model().has_value());
  Command c = stop_command();
  EXPECT_FALSE(rig.server().send_command(c));
  EXPECT_GT(rig.client_driver().counters().connect_attempts, 2U);  // it keeps trying, with backoff
  EXPECT_LT(rig.client_driver().counters().connect_attempts, 20U);
}

TEST(LinkTcp, RobotRestartStartsANewModelNumbering) {
  RigOptions o;
  o.via_proxy = false;
  LinkRig rig(o);
  ASSERT_TRUE(rig.connect());
  LocalModel m = test::sample_model(0);
  ASSERT_EQ(rig.client().submit_local_model(m), LinkClient::Submit::kQueued);
  ASSERT_TRUE(rig.run_until([&] { return rig.ring().empty(); }));
  ASSERT_EQ(rig.server().last_model_seq(), 1U);

  // A new robot process (new boot id) numbers from 1 again; the base must not
  // take its models for duplicates of the old process's.
  ResendRingStorage<16, 65536> storage;
  ResendRing ring(storage);
  LinkClient second(test::key_of(1), ring, 0xFEED);
  ASSERT_EQ(second.configure(LinkClientConfig{}), ClientConfigError::kOk);
  link::LinkClientDriver driver(*hal::net::SocketAddress::parse("127.0.0.1", rig.server_driver().port()), second);
  LocalModel m2 = test::sample_model(5);
  ASSERT_EQ(second.submit_local_model(m2), LinkClient::Submit::kQueued);
  TimePoint now = rig.now();
  for (int i = 0; i < 1000 && !ring.empty(); ++i) {
    driver.service(now);
    rig.server_driver().run_once(0ms, now);
    driver.service(now);
    now += 10ms;
  }
  EXPECT_TRUE(ring.empty());
  const std::vector<LocalModel> got = drain_models(rig.server());
  ASSERT_EQ(got.size(), 2U);
  EXPECT_EQ(got[1].model_seq, 1U);
  EXPECT_NEAR(got[1].stamp_s, test::sample_model(5).stamp_s, 1e-6);
  EXPECT_EQ(rig.server().counters().models_duplicate, 0U);
}

}  // namespace
}  // namespace nbvscout::link
