// The master's bring-up of one drive on hand-made frames: what it sends, in
// what order, and how it handles aborts, timeouts and a drive that reboots.
#include "onboard/base/drive_channel.hpp"

#include <gtest/gtest.h>

namespace nbvscout::base {
namespace {

constexpr std::int64_t kMs = 1'000'000;
using core::CanFrame;

DriveSetup setup() {
  DriveSetup s;
  s.node_id = 3;
  s.heartbeat_ms = 20;
  s.sdo_timeout_ns = 100 * kMs;
  s.sdo_retries = 1;
  s.boot_timeout_ns = 500 * kMs;
  s.profile_accel_counts = 1000;
  s.quick_stop_decel_counts = 2000;
  s.master_heartbeat_timeout_ms = 100;
  return s;
}

// Answers every SDO write of `out` with a download reply.
void ack_sdo(DriveChannel& d, const TxQueue& out, std::int64_t now) {
  for (const core::CanFrame& f : out) {
    if (const auto r = canopen::decode_sdo_request(f, 3)) {
      EXPECT_TRUE(d.on_frame(canopen::encode_sdo_download_reply(3, r->address), now));
    }
  }
}

TEST(DriveChannel, BringUpSequence) {
  DriveChannel d;
  d.configure(setup());
  TxQueue out;
  d.start(0, out);
  ASSERT_EQ(out.size(), 1U);
  EXPECT_EQ(out[0].id, 0x000U);
  EXPECT_EQ(out[0].data[0], 0x82);  // reset communication
  EXPECT_EQ(out[0].data[1], 3);
  out.clear();
  d.update(10 * kMs, out);
  EXPECT_TRUE(out.empty()) << "waits for the boot-up message";
  EXPECT_TRUE(d.on_frame(canopen::encode_heartbeat(3, canopen::NmtState::kBootUp), 20 * kMs));
  EXPECT_FALSE(d.on_frame(canopen::encode_heartbeat(4, canopen::NmtState::kBootUp), 20 * kMs));

  // The SDO writes, one at a time, in order.
  const std::array<std::pair<std::uint16_t, std::uint8_t>, 8> expected{{
      {0x6060, 0}, {0x1016, 1}, {0x1017, 0}, {0x1800, 2}, {0x1801, 2}, {0x6083, 0}, {0x6084, 0}, {0x6085, 0}}};
  std::int64_t now = 30 * kMs;
  for (const auto& [index, sub] : expected) {
    out.clear();
    d.update(now, out);
    ASSERT_EQ(out.size(), 1U) << std::hex << index;
    const auto r = canopen::decode_sdo_request(out[0], 3);
    ASSERT_TRUE(r);
    EXPECT_EQ(r->kind, canopen::SdoRequest::Kind::kDownload);
    EXPECT_EQ(r->address.index, index);
    EXPECT_EQ(r->address.subindex, sub);
    if (index == 0x6060) {
      EXPECT_EQ(r->value, 3U);
    } else if (index == 0x1016) {
      EXPECT_EQ(r->value, (127U << 16U) | 100U);
    } else if (index == 0x1017) {
      EXPECT_EQ(r->value, 20U);
    } else if (index == 0x6085) {
      EXPECT_EQ(r->value, 2000U);
    }
    ack_sdo(d, out, now);
    now += kMs;
  }
  out.clear();
  d.update(now, out);
  ASSERT_EQ(out.size(), 1U);
  EXPECT_EQ(out[0].data[0], 0x01);  // NMT start
  EXPECT_EQ(d.phase(), DriveChannel::Phase::kStarting);
  EXPECT_TRUE(d.on_frame(canopen::encode_heartbeat(3, canopen::NmtState::kOperational), now));
  out.clear();
  d.update(now + kMs, out);
  EXPECT_EQ(d.phase(), DriveChannel::Phase::kOperational);

  // Process data.
  EXPECT_TRUE(d.on_frame(canopen::encode_tpdo1(3, {0x0637, -42}), now));
  EXPECT_TRUE(d.on_frame(canopen::encode_tpdo2(3, {1234}), now));
  EXPECT_EQ(d.position(), -42);
  EXPECT_EQ(d.velocity(), 1234);
  EXPECT_EQ(d.cia402_state(), canopen::cia402::State::kOperationEnabled);
  core::CanFrame bad = canopen::encode_tpdo1(3, {});
  bad.len = 3;
  EXPECT_TRUE(d.on_frame(bad, now));
  EXPECT_EQ(d.counters().bad_frames, 1U);
  const core::CanFrame rpdo = d.rpdo(0x000F, -500);
  EXPECT_EQ(rpdo.id, 0x203U);
  EXPECT_EQ(d.last_controlword(), 0x000F);
}

TEST(DriveChannel, SdoAbortFailsTheBringUp) {
  DriveChannel d;
  d.configure(setup());
  TxQueue out;
  d.start(0, out);
  (void)d.on_frame(canopen::encode_heartbeat(3, canopen::NmtState::kBootUp), kMs);
  out.clear();
  d.update(2 * kMs, out);
  ASSERT_EQ(out.size(), 1U);
  // A drive without profile velocity mode refuses 0x6060 = 3.
  (void)d.on_frame(canopen::encode_sdo_abort(3, {0x6060, 0}, canopen::sdo_abort::kValueRange), 3 * kMs);
  d.update(4 * kMs, out);
  EXPECT_EQ(d.phase(), DriveChannel::Phase::kFailed);
  EXPECT_EQ(d.counters().sdo_aborts, 1U);
  EXPECT_EQ(d.last_abort_code(), canopen::sdo_abort::kValueRange);
}

TEST(DriveChannel, SdoTimeoutRetriesThenFails) {
  DriveChannel d;
  d.configure(setup());
  TxQueue out;
  d.start(0, out);
  (void)d.on_frame(canopen::encode_heartbeat(3, canopen::NmtState::kBootUp), kMs);
  d.update(2 * kMs, out);
  out.clear();
  d.update(150 * kMs, out);  // first timeout: resend
  ASSERT_EQ(out.size(), 1U);
  EXPECT_EQ(canopen::decode_sdo_request(out[0], 3)->address.index, 0x6060);
  EXPECT_EQ(d.counters().sdo_timeouts, 1U);
  d.update(300 * kMs, out);  // second: retries (1) exhausted
  EXPECT_EQ(d.phase(), DriveChannel::Phase::kFailed);
  EXPECT_EQ(d.counters().sdo_timeouts, 2U);
}

TEST(DriveChannel, NoBootUpRetriesResetThenFails) {
  DriveSetup s = setup();
  s.boot_retries = 2;
  DriveChannel d;
  d.configure(s);
  TxQueue out;
  d.start(0, out);
  out.clear();
  d.update(600 * kMs, out);
  EXPECT_EQ(out.size(), 1U);
  d.update(1200 * kMs, out);
  d.update(1800 * kMs, out);
  EXPECT_EQ(d.phase(), DriveChannel::Phase::kFailed);
  EXPECT_EQ(d.counters().boot_retries, 3U);
}

TEST(DriveChannel, UnexpectedBootUpRestartsConfiguration) {
  DriveChannel d;
  d.configure(setup());
  TxQueue out;
  d.start(0, out);
  (void)d.on_frame(canopen::encode_heartbeat(3, canopen::NmtState::kBootUp), kMs);
  std::int64_t now = 2 * kMs;
  for (int i = 0; i < 8; ++i) {
    out.clear();
    d.update(now, out);
    ack_sdo(d, out, now);
    now += kMs;
  }
  d.update(now, out);
  (void)d.on_frame(canopen::encode_heartbeat(3, canopen::NmtState::kOperational), now);
  d.update(now, out);
  ASSERT_EQ(d.phase(), DriveChannel::Phase::kOperational);
  (void)d.on_frame(canopen::encode_heartbeat(3, canopen::NmtState::kBootUp), now);
  EXPECT_EQ(d.counters().unexpected_boots, 1U);
  EXPECT_EQ(d.phase(), DriveChannel::Phase::kConfiguring);
  out.clear();
  d.update(now + kMs, out);
  ASSERT_EQ(out.size(), 1U);
  EXPECT_EQ(canopen::decode_sdo_request(out[0], 3)->address.index, 0x6060) << "starts again from the first write";
}

}  // namespace
}  // namespace nbvscout::base
