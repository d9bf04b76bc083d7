// Decoder for the LMS 2xx measured-values telegrams: 0xB0 (single scans and
// continuous output), 0xB6 (mean of n scans, computed by the sensor), 0xB7
// (the values of a subrange) and 0xBF (the mean of n scans of a subrange).
//
// Data layout after the command byte ([ST] sicktoolbox
// _parseSickScanProfileB0 / B6 / B7 / BF; [TL] Table 7-25, as lms_status.hpp
// names the sources):
//   0xB6 and 0xBF only: the number of averaged scans n (1 byte);
//   0xB7 and 0xBF only: the subrange's first and last beam (u16 LE each,
//     1-based);
//   count word (u16 LE): bits 0-9 the number of values, bit 10 reserved,
//     bits 11-12 the partial-scan index (which quarter-degree offset of an
//     interlaced scan), bit 13 "partial scan", bits 14-15 the units (00 cm,
//     01 mm; 10 dm here, 11 invalid);
//   count x u16 LE values: bits 0-12 the range in the 8/80 m mode, bits 13-15
//     field flags (A, B, dazzle/C);
//   only with real-time indices configured (configuration byte 4 bit 1):
//     the scan index (1 byte) and the telegram index (1 byte), each counting
//     modulo 256 ([ST] reads them in this order; [TL] Table 7-25 adds 2
//     bytes, so the largest telegram is 814 bytes);
//   the sensor's status byte (always last; lms_status.hpp decodes it).
// So the bytes after the values are exactly 1 (status) or 3 (indices and
// status); anything else does not decode.
// Range codes 0x1FF7..0x1FFF are the sensor's codes instead of a range
// (the telegram listing's table of measured-value codes, as the reference
// driver sicktoolbox_wrapper reads it): 0x1FF7 "measured value greater than
// the maximum value" decodes as +inf, no object within range (core/scan.hpp,
// REP-117); the others (0x1FFA channel-1 error, 0x1FFB signal-to-noise too
// small, 0x1FFD overflow, 0x1FFE dazzle, 0x1FFF not valid, ...) and 0 ("too
// close") decode as invalid beams, NaN.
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
  kNotMeasuredValues,  // command is not 0xB0, 0xB6, 0xB7 or 0xBF
  kTooShort,           // data shorter than the count word says
  kTooManyValues,      // more values than the output span holds
  kBadUnits,           // units field 0b11
  kBadTrailer,         // neither 1 nor 3 bytes after the values
};

struct MeasuredValuesHeader {
  std::uint16_t count = 0;
  Units units = Units::kCentimetres;
  bool partial = false;
  std::uint8_t partial_index = 0;
  std::uint8_t averaged_scans = 1;  // n for 0xB6 / 0xBF, 1 otherwise
  std::uint16_t first_beam = 0;     // 0xB7 / 0xBF: the subrange's first beam (1-based), else 0
  std::uint16_t last_beam = 0;      // 0xB7 / 0xBF: its last beam, else 0
  bool has_indices = false;         // real-time indices were sent
  std::uint8_t scan_index = 0;
  std::uint8_t telegram_index = 0;
  std::uint8_t status = 0;          // the sensor's status byte
};

inline constexpr std::uint16_t kRangeMask = 0x1FFF;
inline constexpr std::uint16_t kFirstErrorCode = 0x1FF7;
inline constexpr std::uint16_t kBeyondRangeCode = 0x1FF7;  // no object within range
inline constexpr std::uint16_t kInvalidCode = 0x1FFF;      // measured value not valid

// Decodes the values of `telegram` into metres in `ranges_m` (invalid beams
// become NaN, beams with no object within range +inf). On kOk, header.count values were written.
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
