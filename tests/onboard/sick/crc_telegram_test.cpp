#include <gtest/gtest.h>

#include <array>
#include <vector>

#include "onboard/sick/crc16.hpp"
#include "onboard/sick/telegram.hpp"

namespace nbvscout::sick {
namespace {

using Bytes = std::vector<std::uint8_t>;

// Telegrams from the LMS 2xx documentation.
const Bytes kStartContinuous{0x02, 0x00, 0x02, 0x00, 0x20, 0x24, 0x34, 0x08};
const Bytes kRequestOneScan{0x02, 0x00, 0x02, 0x00, 0x30, 0x01, 0x31, 0x18};
const Bytes kVariant180Half{0x02, 0x00, 0x05, 0x00, 0x3B, 0xB4, 0x00, 0x32, 0x00, 0x3B, 0x1F};

std::uint16_t trailing_crc(const Bytes& t) {
  return static_cast<std::uint16_t>(t[t.size() - 2] | (t[t.size() - 1] << 8));
}

TEST(LmsCrc16, MatchesDocumentedTelegrams) {
  for (const Bytes& t : {kStartContinuous, kRequestOneScan, kVariant180Half}) {
    EXPECT_EQ(lms_crc16(std::span<const std::uint8_t>(t.data(), t.size() - 2)), trailing_crc(t));
  }
}

TEST(LmsCrc16, EmptyInputIsZeroAndOrderMatters) {
  EXPECT_EQ(lms_crc16({}), 0);
  const std::array<std::uint8_t, 2> ab{0x01, 0x02};
  const std::array<std::uint8_t, 2> ba{0x02, 0x01};
  EXPECT_NE(lms_crc16(ab), lms_crc16(ba));
}

TEST(LmsCrc16, IsUsableAtCompileTime) {
  constexpr std::array<std::uint8_t, 6> body{0x02, 0x00, 0x02, 0x00, 0x20, 0x24};
  static_assert(lms_crc16(body) == 0x0834);
}

TEST(EncodeTelegram, ReproducesDocumentedBytes) {
  std::array<std::uint8_t, kMaxTelegramBytes> out{};
  const std::array<std::uint8_t, 1> continuous{mode::kContinuous};
  std::size_t n = encode_telegram(kHostToLms, command::kOperatingMode, continuous, out);
  EXPECT_EQ(Bytes(out.begin(), out.begin() + static_cast<std::ptrdiff_t>(n)), kStartContinuous);

  const std::array<std::uint8_t, 1> one{0x01};
  n = encode_telegram(kHostToLms, command::kRequestMeasuredValues, one, out);
  EXPECT_EQ(Bytes(out.begin(), out.begin() + static_cast<std::ptrdiff_t>(n)), kRequestOneScan);

  const std::array<std::uint8_t, 4> variant{0xB4, 0x00, 0x32, 0x00};
  n = encode_telegram(kHostToLms, command::kVariant, variant, out);
  EXPECT_EQ(Bytes(out.begin(), out.begin() + static_cast<std::ptrdiff_t>(n)), kVariant180Half);
}

TEST(EncodeTelegram, RefusesTooSmallBufferAndOversizedPayload) {
  std::array<std::uint8_t, 7> small{};
  const std::array<std::uint8_t, 1> continuous{mode::kContinuous};
  EXPECT_EQ(encode_telegram(kHostToLms, command::kOperatingMode, continuous, small), 0U);

  std::vector<std::uint8_t> big(kMaxPayload);  // + command byte = 813 > 812
  std::vector<std::uint8_t> out(kMaxTelegramBytes + 16);
  EXPECT_EQ(encode_telegram(kLmsToHost, 0xB0, big, out), 0U);
  big.pop_back();
  EXPECT_EQ(encode_telegram(kLmsToHost, 0xB0, big, out), kMaxTelegramBytes);
}

}  // namespace
}  // namespace nbvscout::sick
