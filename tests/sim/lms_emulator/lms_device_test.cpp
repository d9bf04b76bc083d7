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

// Sends a raw request telegram (command + data) to the device.
void request(LmsDevice& d, std::vector<std::uint8_t> cmd_and_data, double t = 0.0) {
  std::array<std::uint8_t, sick::kMaxTelegramBytes> buf{};
  const std::size_t n = sick::encode_telegram(
      sick::kHostToLms, cmd_and_data[0],
      std::span<const std::uint8_t>(cmd_and_data.data() + 1, cmd_and_data.size() - 1), buf);
  d.receive(std::span<const std::uint8_t>(buf.data(), n), t);
}

std::uint16_t u16_at(const std::vector<std::uint8_t>& v, std::size_t i) {
  return static_cast<std::uint16_t>(v[i] | (v[i + 1] << 8U));
}

// Offsets of the 0xB1 reply as sicktoolbox's SickLMS2xx::_getSickStatus reads
// them (payload offsets, the reply code 0xB1 being payload byte 0; here
// data = payload - 1): operating mode 8, device status 9, variant 18,
// measuring mode 102, scan angle 107-108, resolution 109-110, address 120,
// units 122. Length: 152 status bytes + the status byte (SICK telegram
// listing 8007954, Table 7-34, as the nbvscout notes on it quote).
TEST(LmsDevice, StatusBlockCarriesTheVariantUnitsModeAndAddressAtTheReferenceOffsets) {
  LmsDevice d{DeviceOptions{}};
  request(d, {0x31});
  auto r = replies(d);
  ASSERT_EQ(r.size(), 2U);
  ASSERT_EQ(r[1].command, 0xB1);
  ASSERT_EQ(r[1].data.size(), 153U);
  const auto& s = r[1].data;
  EXPECT_EQ(s[9 - 1], 0) << "device status must read OK";
  EXPECT_EQ(s[8 - 1], 0x25) << "operating mode: monitoring, values on request";
  EXPECT_EQ(u16_at(s, 107 - 1), 180);
  EXPECT_EQ(u16_at(s, 109 - 1), 50);
  EXPECT_EQ(s[122 - 1], 0) << "cm at power-on";
  EXPECT_EQ(s[120 - 1], 0) << "address";
  EXPECT_EQ(s.back(), 0x10);
  // Change variant and units; the block follows.
  request(d, {0x3B, 100, 0, 25, 0});
  request(d, {0x20, 0x00, 'S', 'I', 'C', 'K', '_', 'L', 'M', 'S'});
  (void)replies(d);
  request(d, {0x74});
  r = replies(d);
  ASSERT_EQ(r[1].data.size(), sick::kConfigBytes + 1);
  std::array<std::uint8_t, 1 + sick::kConfigBytes> write{0x77};
  std::copy(r[1].data.begin(), r[1].data.end() - 1, write.begin() + 1);
  write[1 + 6] = 1;  // mm
  request(d, std::vector<std::uint8_t>(write.begin(), write.end()));
  (void)replies(d);
  request(d, {0x31});
  r = replies(d);
  ASSERT_EQ(r[1].data.size(), 153U);
  EXPECT_EQ(u16_at(r[1].data, 107 - 1), 100);
  EXPECT_EQ(u16_at(r[1].data, 109 - 1), 25);
  EXPECT_EQ(r[1].data[122 - 1], 1) << "mm after the 0x77 write";
  EXPECT_EQ(r[1].data[8 - 1], 0x00) << "installation mode";
}

// 0x32 -> 0xB2: pairs of (error type, error number), then the status byte
// (sicktoolbox SickLMS2xx::_getSickErrors: (payload length - 2) / 2 errors).
// sicktoolbox probes the baud rate with this request.
TEST(LmsDevice, AnswersTheErrorRequestWithAnEmptyListWhenHealthyAndTheErrorsWhenNot) {
  LmsDevice healthy{DeviceOptions{}};
  request(healthy, {0x32});
  auto r = replies(healthy);
  ASSERT_EQ(r.size(), 2U);
  EXPECT_TRUE(r[0].ack);
  EXPECT_EQ(r[1].command, 0xB2);
  EXPECT_EQ(r[1].data, (std::vector<std::uint8_t>{0x10}));
  DeviceOptions o;
  o.device_error = true;
  LmsDevice broken{o};
  request(broken, {0x32});
  r = replies(broken);
  ASSERT_EQ(r.size(), 2U);
  ASSERT_EQ(r[1].data.size(), 3U);
  EXPECT_NE(r[1].data[0], 0);
  request(broken, {0x31});
  r = replies(broken);
  EXPECT_NE(r[1].data[9 - 1], 0) << "the status block reports the error too";
}

// 0x20 0x27 start stop (u16 each, 1-based beam indices) streams 0xB7:
// start, stop, count word, values, status. 0x20 0x28 n start stop streams
// 0xBF: n, start, stop, count word, values, status (sicktoolbox
// _switchSickOperatingMode and _parseSickScanProfileB7 / BF).
TEST(LmsDevice, StreamsSubrangesAndMeanSubranges) {
  LmsDevice d{DeviceOptions{}};
  request(d, {0x20, 0x27, 11, 0, 21, 0});
  auto r = replies(d);
  ASSERT_EQ(r.size(), 2U);
  EXPECT_EQ(r[1].command, 0xA0);
  EXPECT_EQ(r[1].data, (std::vector<std::uint8_t>{0x00, 0x10}));
  std::vector<float> ranges(d.beams());
  for (std::size_t i = 0; i < ranges.size(); ++i) ranges[i] = 1.0F + 0.01F * static_cast<float>(i);
  d.on_scan(ranges, 0.0);
  r = replies(d);
  ASSERT_EQ(r.size(), 1U);
  ASSERT_EQ(r[0].command, 0xB7);
  ASSERT_EQ(r[0].data.size(), 4U + 2U + 2U * 11U + 1U);
  EXPECT_EQ(u16_at(r[0].data, 0), 11);
  EXPECT_EQ(u16_at(r[0].data, 2), 21);
  EXPECT_EQ(u16_at(r[0].data, 4) & 0x3FFU, 11);
  EXPECT_EQ(u16_at(r[0].data, 6), 110) << "beam 11 (index 10) at 1.10 m in cm";
  request(d, {0x20, 0x28, 2, 1, 0, 5, 0});
  r = replies(d);
  EXPECT_EQ(r[1].data[0], 0x00);
  d.on_scan(ranges, 0.0);
  d.on_scan(ranges, 0.1);
  r = replies(d);
  ASSERT_EQ(r.size(), 1U);
  ASSERT_EQ(r[0].command, 0xBF);
  ASSERT_EQ(r[0].data.size(), 1U + 4U + 2U + 2U * 5U + 1U);
  EXPECT_EQ(r[0].data[0], 2);
  EXPECT_EQ(u16_at(r[0].data, 1), 1);
  EXPECT_EQ(u16_at(r[0].data, 3), 5);
  EXPECT_EQ(u16_at(r[0].data, 5) & 0x3FFU, 5);
  request(d, {0x20, 0x27, 0, 0, 5, 0});  // beam indices start at 1
  r = replies(d);
  EXPECT_NE(r[1].data[0], 0x00);
}

// With real-time indices configured (configuration byte 4, availability,
// bit 1: sicktoolbox SICK_FLAG_AVAILABILITY_REAL_TIME_INDICES = 0x02), a
// scan telegram carries a scan index and a telegram index byte between the
// values and the status byte (sicktoolbox _parseSickScanProfileB0).
TEST(LmsDevice, AddsRealTimeIndicesBeforeTheStatusByteWhenConfigured) {
  LmsDevice d{DeviceOptions{}};
  request(d, {0x20, 0x00, 'S', 'I', 'C', 'K', '_', 'L', 'M', 'S'});
  request(d, {0x74});
  auto r = replies(d);
  ASSERT_EQ(r.size(), 4U);
  ASSERT_EQ(r[3].data.size(), sick::kConfigBytes + 1);
  std::array<std::uint8_t, 1 + sick::kConfigBytes> write{0x77};
  std::copy(r[3].data.begin(), r[3].data.end() - 1, write.begin() + 1);
  write[1 + 4] |= 0x02U;
  request(d, std::vector<std::uint8_t>(write.begin(), write.end()));
  request(d, {0x20, 0x24});
  (void)replies(d);
  std::vector<float> ranges(d.beams(), 2.0F);
  d.on_scan(ranges, 0.0);
  r = replies(d);
  d.on_scan(ranges, 0.1);
  auto r2 = replies(d);
  ASSERT_EQ(r.size(), 1U);
  ASSERT_EQ(r[0].data.size(), 2U + 2U * 361U + 2U + 1U);
  ASSERT_EQ(r2[0].data.size(), r[0].data.size());
  const std::size_t idx = 2U + 2U * 361U;
  EXPECT_EQ(static_cast<std::uint8_t>(r2[0].data[idx] - r[0].data[idx]), 1) << "scan index counts scans";
  EXPECT_EQ(static_cast<std::uint8_t>(r2[0].data[idx + 1] - r[0].data[idx + 1]), 1);
  EXPECT_EQ(r[0].data.back(), 0x10);
}

}  // namespace
}  // namespace nbvscout::lms_emulator
