// Byte-exact checks of the LMS 2xx layouts onboard/sick writes down, each
// against the source it is taken from:
//   [TL] SICK telegram listing 8007954/Q501 (2006), tables as public notes on
//        it quote them (complete telegrams with their CRC);
//   [ST] sicktoolbox SickLMS2xx.cc (ros-drivers/sicktoolbox 9ad2fbf): the
//        payload offsets its parsers read (payload byte 0 = reply code, so
//        data offset = sicktoolbox offset - 1).
// Offsets are written as literal numbers here, not through the constants
// under test.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <vector>

#include "onboard/sick/lms_commands.hpp"
#include "onboard/sick/lms_status.hpp"
#include "onboard/sick/measured_values.hpp"
#include "onboard/sick/telegram.hpp"

namespace nbvscout::sick {
namespace {

using Bytes = std::vector<std::uint8_t>;

Bytes encoded(std::size_t (*encode)(std::span<std::uint8_t>)) {
  std::array<std::uint8_t, kMaxRequestBytes> out{};
  const std::size_t n = encode(out);
  return Bytes(out.begin(), out.begin() + static_cast<std::ptrdiff_t>(n));
}

void put16(Bytes& b, std::uint16_t v) {
  b.push_back(static_cast<std::uint8_t>(v & 0xFF));
  b.push_back(static_cast<std::uint8_t>(v >> 8));
}

// [TL] Table 7-20: the complete 0xA0 reply "mode changed", which ends in
// the status byte 0x10 that a sound LMS 200 sends.
TEST(LmsLayouts, ModeChangeReplyAndItsStatusByteMatchTheTelegramListing) {
  const Bytes golden{0x02, 0x80, 0x03, 0x00, 0xA0, 0x00, 0x10, 0x16, 0x0A};
  std::array<std::uint8_t, kMaxTelegramBytes> out{};
  const std::array<std::uint8_t, 2> data{kModeChangeDone, kStatusByteOk};
  const std::size_t n = encode_telegram(kLmsToHost, reply::kModeChange, data, out);
  EXPECT_EQ(Bytes(out.begin(), out.begin() + static_cast<std::ptrdiff_t>(n)), golden);
  EXPECT_EQ(severity(0x10), Severity::kOk);
  EXPECT_TRUE(status_byte_healthy(0x10));
  // [TL] section 8: bits 0-2 severity, bit 6 implausible values, bit 7 pollution.
  EXPECT_EQ(severity(0x12), Severity::kWarning);
  EXPECT_FALSE(status_byte_healthy(0x12));
  EXPECT_EQ(severity(0x14), Severity::kFatal);
  EXPECT_TRUE(pollution(0x90));
  EXPECT_FALSE(status_byte_healthy(0x90));
  EXPECT_TRUE(implausible_values(0x50));
  EXPECT_FALSE(status_byte_healthy(0x50));
  EXPECT_TRUE(restart_pending(0x30));
  EXPECT_TRUE(status_byte_healthy(0x11));  // info only
}

// Complete host requests as [TL] / public notes on it list them.
TEST(LmsLayouts, RequestsMatchTheTelegramListing) {
  EXPECT_EQ(encoded(encode_status_request), (Bytes{0x02, 0x00, 0x01, 0x00, 0x31, 0x15, 0x12}));
  EXPECT_EQ(encoded(encode_type_request), (Bytes{0x02, 0x00, 0x01, 0x00, 0x3A, 0x1E, 0x12}));
  EXPECT_EQ(encoded(encode_read_configuration), (Bytes{0x02, 0x00, 0x01, 0x00, 0x74, 0x50, 0x12}));
  EXPECT_EQ(encoded(encode_installation_mode), (Bytes{0x02, 0x00, 0x0A, 0x00, 0x20, 0x00, 0x53, 0x49, 0x43, 0x4B,
                                                      0x5F, 0x4C, 0x4D, 0x53, 0xBE, 0xC5}));
  std::array<std::uint8_t, kMaxRequestBytes> out{};
  std::size_t n = encode_variant(100, 25, out);
  EXPECT_EQ(Bytes(out.begin(), out.begin() + static_cast<std::ptrdiff_t>(n)),
            (Bytes{0x02, 0x00, 0x05, 0x00, 0x3B, 0x64, 0x00, 0x19, 0x00, 0xE7, 0x72}));
  n = encode_mode(mode::kBaud500000, out);
  EXPECT_EQ(Bytes(out.begin(), out.begin() + static_cast<std::ptrdiff_t>(n)),
            (Bytes{0x02, 0x00, 0x02, 0x00, 0x20, 0x48, 0x58, 0x08}));
  n = encode_mode(mode::kStopStreaming, out);
  EXPECT_EQ(Bytes(out.begin(), out.begin() + static_cast<std::ptrdiff_t>(n)),
            (Bytes{0x02, 0x00, 0x02, 0x00, 0x20, 0x25, 0x35, 0x08}));
}

// [ST] _getSickErrors sends the bare command 0x32; _switchSickOperatingMode
// sends 0x20 0x27 start stop and 0x20 0x28 n start stop (u16 LE). The CRC is
// the one checked against [TL]'s telegrams above.
TEST(LmsLayouts, ErrorAndSubrangeRequestsHaveTheReferenceDriversLayout) {
  const Bytes errors = encoded(encode_error_request);
  ASSERT_EQ(errors.size(), 7U);
  EXPECT_EQ(Bytes(errors.begin(), errors.begin() + 5), (Bytes{0x02, 0x00, 0x01, 0x00, 0x32}));
  std::array<std::uint8_t, kMaxRequestBytes> out{};
  std::size_t n = encode_subrange_mode(11, 21, out);
  ASSERT_EQ(n, 12U);
  EXPECT_EQ(Bytes(out.begin(), out.begin() + 9), (Bytes{0x02, 0x00, 0x06, 0x00, 0x20, 0x27, 11, 0, 21}));
  n = encode_mean_subrange_mode(4, 1, 300, out);
  ASSERT_EQ(n, 13U);
  EXPECT_EQ(Bytes(out.begin(), out.begin() + 10), (Bytes{0x02, 0x00, 0x07, 0x00, 0x20, 0x28, 4, 1, 0, 0x2C}));
  EXPECT_EQ(encode_subrange_mode(0, 5, out), 0U);  // beam indices start at 1
  EXPECT_EQ(encode_subrange_mode(6, 5, out), 0U);
  EXPECT_EQ(encode_mean_subrange_mode(1, 1, 5, out), 0U);
}

// [ST] _getSickStatus payload offsets: mode 8, device status 9, variant 18,
// motor revolutions 67, measuring mode 102, angle 107, resolution 109,
// restart mode 111, restart time 112, baud 116, permanent baud 119,
// address 120, field set 121, units 122, laser mode 123, versions 1 and 124.
// [TL] Table 7-34: 152 data bytes; p56: 0x8001 is 500000 baud.
TEST(LmsLayouts, StatusBlockSitsAtTheReferenceDriversOffsets) {
  LmsStatus s;
  s.software_version = {'V', '0', '2', '.', '3', '0', ' '};
  s.prom_version = {'X', '0', '1', '.', '2', '7', ' '};
  s.operating_mode = 0x24;
  s.device_status = 0;
  s.variant = 0;
  s.motor_revolutions = 0x1234;
  s.measuring_mode = 0x02;
  s.angle_deg = 100;
  s.resolution_cdeg = 25;
  s.restart_mode = 3;
  s.restart_time = 0x0506;
  s.baud_word = status_baud_word(500000);
  s.permanent_baud = 1;
  s.address = 7;
  s.field_set = 2;
  s.units = 1;
  s.laser_mode = 9;
  std::array<std::uint8_t, kStatusReplyData + 1> block{};
  ASSERT_EQ(kStatusReplyData, 152U);
  ASSERT_TRUE(encode_status_block(s, block));
  block.back() = 0x10;
  const auto at = [&](std::size_t payload_offset) { return block[payload_offset - 1]; };
  EXPECT_EQ(at(1), 'V');
  EXPECT_EQ(at(7), ' ');
  EXPECT_EQ(at(8), 0x24);
  EXPECT_EQ(at(9), 0);
  EXPECT_EQ(at(18), 0);
  EXPECT_EQ(at(67), 0x34);
  EXPECT_EQ(at(68), 0x12);
  EXPECT_EQ(at(102), 0x02);
  EXPECT_EQ(at(107), 100);
  EXPECT_EQ(at(108), 0);
  EXPECT_EQ(at(109), 25);
  EXPECT_EQ(at(110), 0);
  EXPECT_EQ(at(111), 3);
  EXPECT_EQ(at(112), 0x06);
  EXPECT_EQ(at(113), 0x05);
  EXPECT_EQ(at(116), 0x01);
  EXPECT_EQ(at(117), 0x80);
  EXPECT_EQ(at(119), 1);
  EXPECT_EQ(at(120), 7);
  EXPECT_EQ(at(121), 2);
  EXPECT_EQ(at(122), 1);
  EXPECT_EQ(at(123), 9);
  EXPECT_EQ(at(124), 'X');
  EXPECT_EQ(at(130), ' ');
  LmsStatus back;
  ASSERT_TRUE(decode_status_block(block, back));
  EXPECT_EQ(back.angle_deg, 100);
  EXPECT_EQ(back.resolution_cdeg, 25);
  EXPECT_EQ(back.units, 1);
  EXPECT_EQ(back.address, 7);
  EXPECT_EQ(back.baud_word, 0x8001);
  EXPECT_EQ(back.telegram_status, 0x10);
  EXPECT_EQ(back.prom_version[0], 'X');
  EXPECT_FALSE(decode_status_block(std::span<const std::uint8_t>(block.data(), 146), back));
}

// [ST] _getSickErrors: (type, number) pairs, then the status byte.
TEST(LmsLayouts, ErrorReplyIsPairsThenTheStatusByte) {
  std::array<LmsError, 1> out{};
  EXPECT_EQ(decode_errors(Bytes{0x10}, out), 0);
  EXPECT_EQ(decode_errors(Bytes{0x04, 0x01, 0x10}, out), 1);
  EXPECT_EQ(out[0].type, 0x04);
  EXPECT_EQ(out[0].number, 0x01);
  EXPECT_EQ(decode_errors(Bytes{0x04, 0x01, 0x03, 0x02, 0x10}, out), 2);  // counted, one stored
  EXPECT_EQ(decode_errors(Bytes{0x04, 0x10}, out), -1);
  EXPECT_EQ(decode_errors(Bytes{}, out), -1);
}

// [ST] _parseSickScanProfileB7: start, stop, count word, values, [indices], status.
// [ST] _parseSickScanProfileBF: n, start, stop, count word, values, [indices], status.
TEST(LmsLayouts, SubrangeAndMeanSubrangeTelegramsDecode) {
  Bytes b7;
  put16(b7, 11);
  put16(b7, 13);
  put16(b7, static_cast<std::uint16_t>(3 | (1U << 14)));
  put16(b7, 1000);
  put16(b7, 2000);
  put16(b7, 3000);
  b7.push_back(0x10);
  std::array<float, 8> r{};
  MeasuredValuesHeader h;
  ASSERT_EQ(decode_measured_values(TelegramView{0x80, 0xB7, b7}, h, r), DecodeStatus::kOk);
  EXPECT_EQ(h.first_beam, 11);
  EXPECT_EQ(h.last_beam, 13);
  EXPECT_EQ(h.count, 3);
  EXPECT_NEAR(r[2], 3.0F, 1e-6F);
  Bytes bf{5};
  put16(bf, 1);
  put16(bf, 2);
  put16(bf, 2);
  put16(bf, 50);
  put16(bf, 60);
  bf.push_back(0x10);
  ASSERT_EQ(decode_measured_values(TelegramView{0x80, 0xBF, bf}, h, r), DecodeStatus::kOk);
  EXPECT_EQ(h.averaged_scans, 5);
  EXPECT_EQ(h.first_beam, 1);
  EXPECT_EQ(h.last_beam, 2);
  EXPECT_NEAR(r[1], 0.6F, 1e-6F);
  EXPECT_EQ(h.units, Units::kCentimetres);
}

// [ST] _parseSickScanProfileB0: with real-time indices configured, a scan
// index byte and a telegram index byte follow the values; [TL] Table 7-25
// adds these 2 bytes. Then the status byte.
TEST(LmsLayouts, RealTimeIndicesSitBetweenTheValuesAndTheStatusByte) {
  Bytes b0;
  put16(b0, 2);
  put16(b0, 100);
  put16(b0, 200);
  b0.push_back(0x2A);  // scan index
  b0.push_back(0x07);  // telegram index
  b0.push_back(0x10);
  std::array<float, 4> r{};
  MeasuredValuesHeader h;
  ASSERT_EQ(decode_measured_values(TelegramView{0x80, 0xB0, b0}, h, r), DecodeStatus::kOk);
  EXPECT_TRUE(h.has_indices);
  EXPECT_EQ(h.scan_index, 0x2A);
  EXPECT_EQ(h.telegram_index, 0x07);
  EXPECT_EQ(h.status, 0x10);
  b0.erase(b0.end() - 2);  // two bytes after the values: neither layout
  EXPECT_EQ(decode_measured_values(TelegramView{0x80, 0xB0, b0}, h, r), DecodeStatus::kBadTrailer);
}

}  // namespace
}  // namespace nbvscout::sick
