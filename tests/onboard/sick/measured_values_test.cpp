#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <vector>

#include "onboard/sick/measured_values.hpp"

namespace nbvscout::sick {
namespace {

using Bytes = std::vector<std::uint8_t>;

void put16(Bytes& b, std::uint16_t v) {
  b.push_back(static_cast<std::uint8_t>(v & 0xFF));
  b.push_back(static_cast<std::uint8_t>(v >> 8));
}

TEST(MeasuredValues, DecodesMillimetresFlagsAndErrorCodes) {
  Bytes data;
  put16(data, static_cast<std::uint16_t>(7 | (1U << 14)));  // 7 values, mm
  put16(data, 1234);
  put16(data, static_cast<std::uint16_t>(2000 | 0xE000));  // flag bits set
  put16(data, 0x1FFF);                                     // "measured value not valid"
  put16(data, 0);                                          // too close
  put16(data, 0x1FF7);                                     // "greater than the maximum value"
  put16(data, static_cast<std::uint16_t>(0x1FF7 | 0x2000));  // the same, with a field flag
  put16(data, 0x1FFE);                                     // dazzle
  data.push_back(0x10);                                    // status byte
  std::array<float, 8> ranges{};
  MeasuredValuesHeader h;
  ASSERT_EQ(decode_measured_values(TelegramView{0x80, 0xB0, data}, h, ranges), DecodeStatus::kOk);
  EXPECT_EQ(h.count, 7);
  EXPECT_EQ(h.units, Units::kMillimetres);
  EXPECT_EQ(h.status, 0x10);
  EXPECT_EQ(h.averaged_scans, 1);
  EXPECT_NEAR(ranges[0], 1.234F, 1e-6F);
  EXPECT_NEAR(ranges[1], 2.000F, 1e-6F);
  EXPECT_TRUE(std::isnan(ranges[2]));
  EXPECT_TRUE(std::isnan(ranges[3]));
  // No object within range is free space up to it, not an invalid beam.
  EXPECT_TRUE(std::isinf(ranges[4]) && ranges[4] > 0.0F);
  EXPECT_TRUE(std::isinf(ranges[5]) && ranges[5] > 0.0F);
  EXPECT_TRUE(std::isnan(ranges[6]));
}

TEST(MeasuredValues, DecodesCentimetresAndPartialScanBits) {
  Bytes data;
  put16(data, static_cast<std::uint16_t>(2 | (1U << 13) | (2U << 11)));  // cm, partial, index 2
  put16(data, 812);
  put16(data, 8182);  // largest valid cm value: 81.82 m
  data.push_back(0x00);
  std::array<float, 2> ranges{};
  MeasuredValuesHeader h;
  ASSERT_EQ(decode_measured_values(TelegramView{0x80, 0xB0, data}, h, ranges), DecodeStatus::kOk);
  EXPECT_EQ(h.units, Units::kCentimetres);
  EXPECT_TRUE(h.partial);
  EXPECT_EQ(h.partial_index, 2);
  EXPECT_NEAR(ranges[0], 8.12F, 1e-5F);
  EXPECT_NEAR(ranges[1], 81.82F, 1e-4F);
}

TEST(MeasuredValues, DecodesMeanValuesReply) {
  Bytes data{5};  // mean of 5 scans
  put16(data, static_cast<std::uint16_t>(1 | (1U << 14)));
  put16(data, 4321);
  data.push_back(0x00);
  std::array<float, 1> ranges{};
  MeasuredValuesHeader h;
  ASSERT_EQ(decode_measured_values(TelegramView{0x80, 0xB6, data}, h, ranges), DecodeStatus::kOk);
  EXPECT_EQ(h.averaged_scans, 5);
  EXPECT_NEAR(ranges[0], 4.321F, 1e-6F);
}

TEST(MeasuredValues, RejectsShortWrongOrOversizedReplies) {
  std::array<float, 2> ranges{};
  MeasuredValuesHeader h;
  Bytes data;
  put16(data, 3);  // claims 3 values
  put16(data, 100);
  data.push_back(0);
  EXPECT_EQ(decode_measured_values(TelegramView{0x80, 0xB0, data}, h, ranges), DecodeStatus::kTooShort);
  EXPECT_EQ(decode_measured_values(TelegramView{0x80, 0xB1, data}, h, ranges),
            DecodeStatus::kNotMeasuredValues);
  Bytes three;
  put16(three, 3);
  for (int i = 0; i < 3; ++i) put16(three, 100);
  three.push_back(0);
  EXPECT_EQ(decode_measured_values(TelegramView{0x80, 0xB0, three}, h, ranges),
            DecodeStatus::kTooManyValues);
  Bytes units;
  put16(units, static_cast<std::uint16_t>(1 | (3U << 14)));
  put16(units, 100);
  units.push_back(0);
  EXPECT_EQ(decode_measured_values(TelegramView{0x80, 0xB0, units}, h, ranges), DecodeStatus::kBadUnits);
  EXPECT_EQ(decode_measured_values(TelegramView{0x80, 0xB0, {}}, h, ranges), DecodeStatus::kTooShort);
}

}  // namespace
}  // namespace nbvscout::sick
