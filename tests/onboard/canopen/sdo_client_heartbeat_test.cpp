// The SDO client's transfer states and the heartbeat consumer's timing, on
// hand-made frames and times.
#include <gtest/gtest.h>

#include "onboard/canopen/heartbeat_consumer.hpp"
#include "onboard/canopen/sdo_client.hpp"

namespace nbvscout::canopen {
namespace {

constexpr std::int64_t kMs = 1'000'000;

TEST(SdoClient, DownloadCompletesOnMatchingReplyOnly) {
  SdoClient c;
  c.configure(4, 100 * kMs);
  const auto req = c.start_download({0x6060, 0}, 3, 1, 0);
  ASSERT_TRUE(req);
  EXPECT_EQ(req->id, 0x604U);
  EXPECT_FALSE(c.start_download({0x1017, 0}, 20, 2, 0)) << "second transfer while one is pending";
  EXPECT_FALSE(c.on_frame(encode_sdo_download_reply(5, {0x6060, 0}))) << "another node's reply";
  EXPECT_TRUE(c.on_frame(encode_sdo_download_reply(4, {0x1017, 0})));  // wrong object: protocol error
  EXPECT_EQ(c.protocol_errors(), 1U);
  EXPECT_EQ(c.poll(10 * kMs), SdoClient::State::kPending);
  EXPECT_TRUE(c.on_frame(encode_sdo_download_reply(4, {0x6060, 0})));
  EXPECT_EQ(c.poll(20 * kMs), SdoClient::State::kDone);
}

TEST(SdoClient, UploadAbortAndTimeout) {
  SdoClient c;
  c.configure(1, 100 * kMs);
  ASSERT_TRUE(c.start_upload({0x6041, 0}, 0));
  EXPECT_TRUE(c.on_frame(encode_sdo_upload_reply(1, {0x6041, 0}, 0x0637, 2)));
  EXPECT_EQ(c.poll(1), SdoClient::State::kDone);
  EXPECT_EQ(c.value(), 0x0637U);

  ASSERT_TRUE(c.start_download({0x2000, 0}, 1, 1, 0));
  EXPECT_TRUE(c.on_frame(encode_sdo_abort(1, {0x2000, 0}, sdo_abort::kNoObject)));
  EXPECT_EQ(c.poll(1), SdoClient::State::kAborted);
  EXPECT_EQ(c.value(), sdo_abort::kNoObject);

  ASSERT_TRUE(c.start_download({0x6060, 0}, 3, 1, 1000 * kMs));
  EXPECT_EQ(c.poll(1100 * kMs), SdoClient::State::kPending);
  EXPECT_EQ(c.poll(1100 * kMs + 1), SdoClient::State::kTimedOut);
  EXPECT_TRUE(c.on_frame(encode_sdo_download_reply(1, {0x6060, 0})));  // late reply: counted, ignored
  EXPECT_EQ(c.poll(1200 * kMs), SdoClient::State::kTimedOut);
  EXPECT_EQ(c.protocol_errors(), 1U);
}

TEST(HeartbeatConsumer, LostAfterThreePeriodsOnceAndBackOnNextHeartbeat) {
  HeartbeatConsumer h;
  h.configure(20 * kMs, 3);
  EXPECT_FALSE(h.check(1000 * kMs)) << "a node never heard is not lost";
  EXPECT_EQ(h.state(), HeartbeatConsumer::State::kWaiting);
  h.on_heartbeat(NmtState::kOperational, 1000 * kMs);
  EXPECT_FALSE(h.check(1060 * kMs));  // exactly three periods: still alive
  EXPECT_TRUE(h.check(1060 * kMs + 1));
  EXPECT_FALSE(h.check(1100 * kMs)) << "one loss is reported once";
  EXPECT_EQ(h.state(), HeartbeatConsumer::State::kLost);
  EXPECT_EQ(h.losses(), 1U);
  h.on_heartbeat(NmtState::kOperational, 1200 * kMs);
  EXPECT_EQ(h.state(), HeartbeatConsumer::State::kAlive);
  EXPECT_EQ(h.nmt_state(), NmtState::kOperational);
}

}  // namespace
}  // namespace nbvscout::canopen
