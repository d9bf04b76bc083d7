// NMT, heartbeat, SDO and PDO frames against hand-made bytes from CiA 301 /
// CiA 402 examples.
#include <gtest/gtest.h>

#include "onboard/canopen/nmt.hpp"
#include "onboard/canopen/pdo.hpp"
#include "onboard/canopen/sdo.hpp"

namespace nbvscout::canopen {
namespace {

core::CanFrame frame(std::uint32_t id, std::initializer_list<std::uint8_t> bytes) {
  core::CanFrame f;
  f.id = id;
  f.len = static_cast<std::uint8_t>(bytes.size());
  std::size_t i = 0;
  for (const std::uint8_t b : bytes) f.data[i++] = b;
  return f;
}

void expect_bytes(const core::CanFrame& f, std::uint32_t id, std::initializer_list<std::uint8_t> bytes) {
  EXPECT_EQ(f.id, id);
  ASSERT_EQ(f.len, bytes.size());
  std::size_t i = 0;
  for (const std::uint8_t b : bytes) EXPECT_EQ(f.data[i++], b) << "byte " << (i - 1);
}

TEST(Nmt, EncodesStartAndResetCommunication) {
  expect_bytes(encode_nmt(NmtCommand::kStart, 5), 0x000, {0x01, 0x05});
  expect_bytes(encode_nmt(NmtCommand::kResetCommunication, 0x7F), 0x000, {0x82, 0x7F});
}

TEST(Nmt, DecodesOnlyValidCommands) {
  const auto r = decode_nmt(frame(0x000, {0x81, 0x00}));
  ASSERT_TRUE(r);
  EXPECT_EQ(r->command, NmtCommand::kResetNode);
  EXPECT_EQ(r->node, 0);
  EXPECT_FALSE(decode_nmt(frame(0x000, {0x03, 0x01})));  // no such command
  EXPECT_FALSE(decode_nmt(frame(0x000, {0x01})));        // short
  EXPECT_FALSE(decode_nmt(frame(0x001, {0x01, 0x01})));  // not the NMT id
}

TEST(Heartbeat, RoundTripsAndRejectsOthers) {
  expect_bytes(encode_heartbeat(3, NmtState::kOperational), 0x703, {0x05});
  EXPECT_EQ(decode_heartbeat(frame(0x703, {0x7F}), 3), NmtState::kPreOperational);
  EXPECT_EQ(decode_heartbeat(frame(0x703, {0x00}), 3), NmtState::kBootUp);
  EXPECT_EQ(decode_heartbeat(frame(0x703, {0x85}), 3), NmtState::kOperational);  // toggle bit ignored
  EXPECT_FALSE(decode_heartbeat(frame(0x703, {0x05}), 4));
  EXPECT_FALSE(decode_heartbeat(frame(0x703, {0x06}), 3));
  EXPECT_FALSE(decode_heartbeat(frame(0x703, {0x05, 0x00}), 3));
}

TEST(Sdo, ExpeditedDownloadCommandSpecifierBySize) {
  // Write 0x6060:00 = 3 (one byte) to node 1: 2F 60 60 00 03 00 00 00.
  expect_bytes(encode_sdo_download(1, {0x6060, 0}, 3, 1), 0x601, {0x2F, 0x60, 0x60, 0x00, 0x03, 0, 0, 0});
  // Write 0x1017:00 = 20 ms (two bytes): 2B 17 10 00 14 00 00 00.
  expect_bytes(encode_sdo_download(2, {0x1017, 0}, 20, 2), 0x602, {0x2B, 0x17, 0x10, 0x00, 0x14, 0, 0, 0});
  expect_bytes(encode_sdo_download(2, {0x6083, 0}, 0x01020304, 4), 0x602,
               {0x23, 0x83, 0x60, 0x00, 0x04, 0x03, 0x02, 0x01});
  // Bytes beyond the size are cleared.
  expect_bytes(encode_sdo_download(1, {0x1800, 2}, 0xFFFF01, 1), 0x601, {0x2F, 0x00, 0x18, 0x02, 0x01, 0, 0, 0});
}

TEST(Sdo, ServerDecodesRequests) {
  const auto w = decode_sdo_request(frame(0x601, {0x2B, 0x17, 0x10, 0x00, 0x14, 0x00, 0xAA, 0xBB}), 1);
  ASSERT_TRUE(w);
  EXPECT_EQ(w->kind, SdoRequest::Kind::kDownload);
  EXPECT_EQ(w->address, (SdoAddress{0x1017, 0}));
  EXPECT_EQ(w->size, 2);
  EXPECT_EQ(w->value, 20U);  // bytes past the size are not data
  const auto r = decode_sdo_request(frame(0x601, {0x40, 0x41, 0x60, 0x00, 0, 0, 0, 0}), 1);
  ASSERT_TRUE(r);
  EXPECT_EQ(r->kind, SdoRequest::Kind::kUpload);
  EXPECT_EQ(r->address.index, 0x6041);
  const auto seg = decode_sdo_request(frame(0x601, {0x21, 0x00, 0x20, 0x00, 8, 0, 0, 0}), 1);  // segmented
  ASSERT_TRUE(seg);
  EXPECT_EQ(seg->kind, SdoRequest::Kind::kUnsupported);
  EXPECT_FALSE(decode_sdo_request(frame(0x602, {0x40, 0, 0, 0, 0, 0, 0, 0}), 1));
  const auto short_frame = decode_sdo_request(frame(0x601, {0x40, 0x41, 0x60}), 1);
  ASSERT_TRUE(short_frame);
  EXPECT_EQ(short_frame->kind, SdoRequest::Kind::kUnsupported);
}

TEST(Sdo, ClientDecodesReplies) {
  const auto done = decode_sdo_reply(frame(0x581, {0x60, 0x60, 0x60, 0x00, 0, 0, 0, 0}), 1);
  ASSERT_TRUE(done);
  EXPECT_EQ(done->kind, SdoReply::Kind::kDownloadDone);
  EXPECT_EQ(done->address, (SdoAddress{0x6060, 0}));
  const auto data = decode_sdo_reply(frame(0x581, {0x4B, 0x41, 0x60, 0x00, 0x37, 0x02, 0xEE, 0xEE}), 1);
  ASSERT_TRUE(data);
  EXPECT_EQ(data->kind, SdoReply::Kind::kUploadData);
  EXPECT_EQ(data->size, 2);
  EXPECT_EQ(data->value, 0x0237U);
  const auto abort = decode_sdo_reply(frame(0x581, {0x80, 0x00, 0x20, 0x00, 0x00, 0x00, 0x02, 0x06}), 1);
  ASSERT_TRUE(abort);
  EXPECT_EQ(abort->kind, SdoReply::Kind::kAbort);
  EXPECT_EQ(abort->value, sdo_abort::kNoObject);
  expect_bytes(encode_sdo_abort(1, {0x2000, 0}, sdo_abort::kNoObject), 0x581,
               {0x80, 0x00, 0x20, 0x00, 0x00, 0x00, 0x02, 0x06});
  expect_bytes(encode_sdo_upload_reply(1, {0x6041, 0}, 0x0237, 2), 0x581,
               {0x4B, 0x41, 0x60, 0x00, 0x37, 0x02, 0, 0});
}

TEST(Pdo, LayoutsAreLittleEndian) {
  // Controlword 0x000F, target velocity -1000 (0xFFFFFC18).
  expect_bytes(encode_rpdo1(1, {0x000F, -1000}), 0x201, {0x0F, 0x00, 0x18, 0xFC, 0xFF, 0xFF});
  const auto t1 = decode_tpdo1(frame(0x182, {0x37, 0x02, 0x78, 0x56, 0x34, 0x12}), 2);
  ASSERT_TRUE(t1);
  EXPECT_EQ(t1->statusword, 0x0237);
  EXPECT_EQ(t1->position, 0x12345678);
  const auto t2 = decode_tpdo2(frame(0x282, {0xFF, 0xFF, 0xFF, 0x7F}), 2);
  ASSERT_TRUE(t2);
  EXPECT_EQ(t2->velocity, 0x7FFFFFFF);
  EXPECT_FALSE(decode_tpdo1(frame(0x182, {0x37, 0x02, 0x78}), 2));  // wrong length
  EXPECT_FALSE(decode_tpdo2(frame(0x281, {0, 0, 0, 0}), 2));         // other node
  const auto r = decode_rpdo1(encode_rpdo1(9, {0x0080, 123456}), 9);
  ASSERT_TRUE(r);
  EXPECT_EQ(r->controlword, 0x0080);
  EXPECT_EQ(r->target_velocity, 123456);
  EXPECT_TRUE(is_sync(encode_sync()));
  EXPECT_FALSE(is_sync(frame(0x081, {})));
}

}  // namespace
}  // namespace nbvscout::canopen
