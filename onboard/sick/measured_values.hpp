// Decoder for the LMS 2xx measured-values replies 0xB0 (single scans and
// continuous output) and 0xB6 (mean of n scans, computed by the sensor).
//
// Data layout after the command byte:
//   count word (u16 LE): bits 0-9 the number of values, bits 11-12 the
//     partial-scan index, bit 13 "partial scan", bits 14-15 the units
//     (00 cm, 01 mm, 10 dm);
//   for 0xB6 only: the number of averaged scans (1 byte) precedes the count;
//   count x u16 LE values: bits 0-12 the range in the 8/80 m mode, bits 13-15
//     field flags (A, B, dazzle/C);
//   an optional telegram index (2 bytes) in real-time index modes;
//   the sensor's status byte (always last).
// Range codes 0x1FF7..0x1FFF are the sensor's error codes (no echo, dazzle,
// overflow, ...) and 0 is "too close": they all decode as invalid beams.
//
// Memory: writes into a caller-provided span of ranges; no heap. O(count).
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>

#include "onboard/sick/telegram.hpp"

namespace nbvscout::sick {

enum class Units : std::uint8_t { kCentimetres = 0, kMillimetres = 1, kDecimetres = 2 };

enum class [[nodiscard]] DecodeStatus : std::uint8_t {
  kOk,
  kNotMeasuredValues,  // command is neither 0xB0 nor 0xB6
  kTooShort,           // data shorter than the count word says
  kTooManyValues,      // more values than the output span holds
  kBadUnits,           // units field 0b11
};

struct MeasuredValuesHeader {
  std::uint16_t count = 0;
  Units units = Units::kCentimetres;
  bool partial = false;
  std::uint8_t partial_index = 0;
  std::uint8_t averaged_scans = 1;  // n for 0xB6, 1 for 0xB0
  std::uint8_t status = 0;          // the sensor's status byte
};

inline constexpr std::uint16_t kRangeMask = 0x1FFF;
inline constexpr std::uint16_t kFirstErrorCode = 0x1FF7;

// Decodes the values of `telegram` into metres in `ranges_m` (invalid beams
// become NaN). On kOk, header.count values were written.
DecodeStatus decode_measured_values(const TelegramView& telegram, MeasuredValuesHeader& header,
                                    std::span<float> ranges_m) noexcept;

// Metres per range unit.
[[nodiscard]] constexpr float metres_per_unit(Units u) noexcept {
  switch (u) {
    case Units::kMillimetres:
      return 0.001F;
    case Units::kDecimetres:
      return 0.1F;
    case Units::kCentimetres:
      break;
  }
  return 0.01F;
}

}  // namespace nbvscout::sick
