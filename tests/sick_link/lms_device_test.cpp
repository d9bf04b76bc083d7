// The emulator's LMS 200 command handling against the documented replies.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <vector>

#include "onboard/sick/lms_commands.hpp"
#include "onboard/sick/measured_values.hpp"
#include "onboard/sick/telegram_framer.hpp"
#include "sim/lms_emulator/lms_device.hpp"

namespace nbvscout::lms_emulator {
namespace {

using sick::TelegramFramer;

struct Reply {
  bool ack = false;
  bool nak = false;
  std::uint8_t command = 0;
  std::vector<std::uint8_t> data;
  std::uint32_t baud = 0;
};

void send(LmsDevice& d, std::size_t (*encode)(std::span<std::uint8_t>)) {
  std::array<std::uint8_t, sick::kMaxRequestBytes> buf{};
  const std::size_t n = encode(buf);
  d.receive(std::span<const std::uint8_t>(buf.data(), n), 0.0);
}

void send_mode(LmsDevice& d, std::uint8_t m) {
  std::array<std::uint8_t, sick::kMaxRequestBytes> buf{};
  const std::size_t n = sick::encode_mode(m, buf);
  d.receive(std::span<const std::uint8_t>(buf.data(), n), 0.0);
}

std::vector<Reply> replies(LmsDevice& d) {
  std::vector<Reply> out;
  TelegramFramer framer;
  for (const WireSegment& s : d.queue()) {
    framer.feed(s.bytes, [&](TelegramFramer::Event e, const sick::TelegramView& v) {
      Reply r;
      r.baud = s.baud;
      r.ack = e == TelegramFramer::Event::kAckByte;
      r.nak = e == TelegramFramer::Event::kNakByte;
      if (e == TelegramFramer::Event::kTelegram) {
        EXPECT_EQ(v.address, sick::kLmsToHost);
        r.command = v.command;
        r.data.assign(v.data.begin(), v.data.end());
      }
      out.push_back(r);
    });
  }
  d.drop_queue();
  return out;
}

TEST(LmsDevice, AcknowledgesThenAnswersStatusAndType) {
  LmsDevice d{DeviceOptions{}};
  send(d, sick::encode_status_request);
  auto r = replies(d);
  ASSERT_EQ(r.size(), 2U);
  EXPECT_TRUE(r[0].ack);
  EXPECT_EQ(r[1].command, sick::reply::kStatus);
  EXPECT_EQ(r[1].data.size(), sick::kStatusReplyData + 1);  // + status byte
  EXPECT_EQ(r[1].baud, 9600U);
  send(d, sick::encode_type_request);
  r = replies(d);
  ASSERT_EQ(r.size(), 2U);
  EXPECT_EQ(r[1].command, sick::reply::kType);
  EXPECT_EQ(std::string(r[1].data.begin(), r[1].data.begin() + 6), "LMS200");
}

TEST(LmsDevice, NaksABadCrcAndAnUnknownCommand) {
  LmsDevice d{DeviceOptions{}};
  std::array<std::uint8_t, sick::kMaxRequestBytes> buf{};
  const std::size_t n = sick::encode_status_request(buf);
  buf[n - 1] ^= 0x01U;
  d.receive(std::span<const std::uint8_t>(buf.data(), n), 0.0);
  auto r = replies(d);
  ASSERT_EQ(r.size(), 1U);
  EXPECT_TRUE(r[0].nak);
  const std::size_t m = sick::encode_telegram(sick::kHostToLms, 0x55, {}, buf);
  d.receive(std::span<const std::uint8_t>(buf.data(), m), 0.0);
  r = replies(d);
  ASSERT_EQ(r.size(), 1U);
  EXPECT_TRUE(r[0].nak);
  EXPECT_EQ(d.counters().naks, 2U);
}

TEST(LmsDevice, VariantChangeMidStreamStopsTheStream) {
  DeviceOptions o;
  o.initially_streaming = true;
  LmsDevice d{o};
  std::array<std::uint8_t, sick::kMaxRequestBytes> buf{};
  const std::size_t n = sick::encode_variant(180, 100, buf);
  d.receive(std::span<const std::uint8_t>(buf.data(), n), 0.0);
  const auto r = replies(d);
  ASSERT_EQ(r.size(), 2U);
  EXPECT_EQ(r[1].command, sick::reply::kVariant);
  EXPECT_EQ(r[1].data, (std::vector<std::uint8_t>{1, 180, 0, 100, 0, 0x10}));
  EXPECT_FALSE(d.streaming());
  EXPECT_EQ(d.beams(), 181U);
  const std::size_t bad = sick::encode_variant(180, 25, buf);
  d.receive(std::span<const std::uint8_t>(buf.data(), bad), 0.0);
  EXPECT_EQ(replies(d)[1].data[0], 0);  // refused, current variant echoed
  EXPECT_EQ(d.beams(), 181U);
}

TEST(LmsDevice, WritesConfigurationOnlyInInstallationMode) {
  LmsDevice d{DeviceOptions{}};
  send(d, sick::encode_read_configuration);
  auto r = replies(d);
  ASSERT_EQ(r.size(), 2U);
  ASSERT_EQ(r[1].data.size(), sick::kConfigBytes + 1);
  EXPECT_EQ(r[1].data[sick::kConfigUnitsOffset], sick::kConfigUnitsCentimetres);
  std::vector<std::uint8_t> config(r[1].data.begin(), r[1].data.end() - 1);
  config[sick::kConfigUnitsOffset] = sick::kConfigUnitsMillimetres;
  std::array<std::uint8_t, sick::kMaxRequestBytes> buf{};
  std::size_t n = sick::encode_write_configuration(config, buf);
  d.receive(std::span<const std::uint8_t>(buf.data(), n), 0.0);
  r = replies(d);
  EXPECT_EQ(r[1].data[0], 0);  // not in installation mode
  EXPECT_FALSE(d.millimetres());
  n = sick::encode_installation_mode(buf);
  d.receive(std::span<const std::uint8_t>(buf.data(), n), 0.0);
  EXPECT_EQ(replies(d)[1].data[0], sick::kModeChangeDone);
  n = sick::encode_write_configuration(config, buf);
  d.receive(std::span<const std::uint8_t>(buf.data(), n), 1.0);
  ASSERT_EQ(d.queue().size(), 2U);
  EXPECT_NEAR(d.queue().back().not_before_s, 1.1, 1e-9);  // after the EEPROM write
  r = replies(d);
  EXPECT_EQ(r[1].data[0], 1);
  EXPECT_TRUE(d.millimetres());
}

TEST(LmsDevice, BaudChangeIsAnsweredAtTheOldRate) {
  LmsDevice d{DeviceOptions{}};
  send_mode(d, sick::mode::kBaud500000);
  const auto r = replies(d);
  ASSERT_EQ(r.size(), 2U);
  EXPECT_EQ(r[1].command, sick::reply::kModeChange);
  EXPECT_EQ(r[1].baud, 9600U);
  EXPECT_EQ(d.baud(), 500000U);
  send(d, sick::encode_status_request);
  EXPECT_EQ(replies(d)[1].baud, 500000U);
}

TEST(LmsDevice, StreamsScansInTheConfiguredUnitsAndMeansOfN) {
  LmsDevice d{DeviceOptions{}};
  send_mode(d, sick::mode::kContinuous);
  (void)replies(d);
  std::vector<float> ranges(d.beams(), 2.345F);
  ranges[3] = std::nanf("");
  d.on_scan(ranges, 0.0);
  d.on_scan(ranges, 0.01);  // wire still busy: waits
  d.on_scan(ranges, 0.02);  // replaces the waiting one
  EXPECT_EQ(d.counters().scans_not_sent, 1U);
  ASSERT_EQ(d.queue().size(), 1U);
  d.queue().pop_front();
  d.on_wire_idle(0.03);  // the newest goes as soon as the wire is free
  ASSERT_EQ(d.queue().size(), 1U);
  EXPECT_TRUE(d.queue().front().scan);
  auto r = replies(d);
  ASSERT_EQ(r.size(), 1U);
  EXPECT_EQ(r[0].command, sick::reply::kMeasuredValues);
  sick::MeasuredValuesHeader h;
  std::vector<float> out(401);
  const sick::TelegramView v{sick::kLmsToHost, r[0].command, r[0].data};
  ASSERT_EQ(sick::decode_measured_values(v, h, out), sick::DecodeStatus::kOk);
  EXPECT_EQ(h.count, 361);
  EXPECT_EQ(h.units, sick::Units::kCentimetres);
  EXPECT_NEAR(out[0], 2.35, 1e-6);  // cm resolution
  EXPECT_TRUE(std::isnan(out[3]));

  std::array<std::uint8_t, sick::kMaxRequestBytes> buf{};
  const std::size_t n = sick::encode_mean_values_mode(3, buf);
  d.receive(std::span<const std::uint8_t>(buf.data(), n), 0.0);
  (void)replies(d);
  for (float x : {1.0F, 2.0F, 4.5F}) {
    std::fill(ranges.begin(), ranges.end(), x);
    d.on_scan(ranges, 0.0);
  }
  r = replies(d);
  ASSERT_EQ(r.size(), 1U);
  EXPECT_EQ(r[0].command, sick::reply::kMeanMeasuredValues);
  const sick::TelegramView m{sick::kLmsToHost, r[0].command, r[0].data};
  ASSERT_EQ(sick::decode_measured_values(m, h, out), sick::DecodeStatus::kOk);
  EXPECT_EQ(h.averaged_scans, 3);
  EXPECT_NEAR(out[10], 2.5, 1e-6);
}

}  // namespace
}  // namespace nbvscout::lms_emulator
