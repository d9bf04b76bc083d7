// The emulated drive's SDO server and NMT on hand-made frames: what a wrong
// request gets back, and that PDOs follow NMT and the transmission type.
#include "sim/drive_emulator/emulated_drive.hpp"

#include <gtest/gtest.h>

#include "onboard/canopen/pdo.hpp"

namespace nbvscout::drive_emulator {
namespace {

namespace co = canopen;

co::SdoReply ask(EmulatedDrive& d, const core::CanFrame& request) {
  EmulatedDrive::Frames out;
  d.on_frame(request, 0, out);
  EXPECT_EQ(out.size(), 1U);
  if (out.empty()) return {};
  const auto reply = co::decode_sdo_reply(out[0], d.node_id());
  EXPECT_TRUE(reply);
  return reply.value_or(co::SdoReply{});
}

TEST(EmulatedDrive, SdoServerAbortsWhatADriveWouldRefuse) {
  EmulatedDrive d({5, 0.0, 1});
  EmulatedDrive::Frames out;
  d.power_on(0, out);
  ASSERT_EQ(out.size(), 1U);
  EXPECT_EQ(co::decode_heartbeat(out[0], 5), co::NmtState::kBootUp);

  EXPECT_EQ(ask(d, co::encode_sdo_download(5, {0x2000, 0}, 1, 1)).value, co::sdo_abort::kNoObject);
  EXPECT_EQ(ask(d, co::encode_sdo_download(5, {0x6041, 0}, 1, 2)).value, co::sdo_abort::kReadOnly);
  EXPECT_EQ(ask(d, co::encode_sdo_download(5, {0x6060, 0}, 3, 2)).value, co::sdo_abort::kLengthMismatch);
  EXPECT_EQ(ask(d, co::encode_sdo_download(5, {0x6060, 0}, 1, 1)).value, co::sdo_abort::kValueRange);
  EXPECT_EQ(ask(d, co::encode_sdo_download(5, {0x1800, 1}, 1, 1)).value, co::sdo_abort::kNoSubindex);
  EXPECT_EQ(ask(d, co::encode_sdo_download(5, {0x6060, 0}, 3, 1)).kind, co::SdoReply::Kind::kDownloadDone);
  EXPECT_EQ(d.mode(), 3);
  const co::SdoReply type = ask(d, co::encode_sdo_upload(5, {0x1000, 0}));
  EXPECT_EQ(type.kind, co::SdoReply::Kind::kUploadData);
  EXPECT_EQ(type.value & 0xFFFFU, 402U);
}

TEST(EmulatedDrive, TpdosOnlyWhenOperationalAndSynchronous) {
  EmulatedDrive d({5, 0.0, 1});
  EmulatedDrive::Frames out;
  d.power_on(0, out);
  out.clear();
  d.on_frame(co::encode_sync(), 0, out);
  EXPECT_TRUE(out.empty()) << "pre-operational: no PDOs";
  d.on_frame(co::encode_nmt(co::NmtCommand::kStart, 5), 0, out);
  d.on_frame(co::encode_sync(), 0, out);
  EXPECT_TRUE(out.empty()) << "transmission type 255 is not synchronous";
  (void)ask(d, co::encode_sdo_download(5, {0x1800, 2}, 1, 1));
  d.on_frame(co::encode_sync(), 0, out);
  ASSERT_EQ(out.size(), 1U);
  EXPECT_TRUE(co::decode_tpdo1(out[0], 5));
  out.clear();
  d.set_silent(true);
  d.on_frame(co::encode_sync(), 0, out);
  EXPECT_TRUE(out.empty());
}

}  // namespace
}  // namespace nbvscout::drive_emulator
