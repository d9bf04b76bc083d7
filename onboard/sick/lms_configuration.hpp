// The LMS 2xx configuration block read by 0x74 and written by 0x77.
//
// The block is kConfigBytes long; the driver changes only the measuring
// units byte (0 = cm, 80 m range; 1 = mm, 8 m range) and writes every other
// byte back as read, so settings it does not know about survive. Offsets:
//   0-1 blanking (u16), 2-3 sensitivity / peak threshold (u16),
//   4 availability, 5 measuring mode, 6 measuring units, 7 temporary field,
//   8 subtractive fields, 9 multiple evaluation, 10 restart, 11 restart time,
//   12 multiple evaluation for suppressed objects, 13-27 contours A-C,
//   28 pixel-oriented evaluation, 29 single measured value evaluation,
//   30-31 field B/C restart times, 32-33 multiple evaluation for dazzle.
// Sources: [ST] sicktoolbox _parseSickConfigProfile / _setSickConfig (the
// same offsets, 34 bytes); [TL] Table 7-122 (34 bytes; older firmware 32).
// Byte 4 bit 1 (0x02) asks for real-time indices in every scan telegram
// ([ST] SICK_FLAG_AVAILABILITY_REAL_TIME_INDICES; measured_values.hpp).
// 0xF4 data: the block, then the status byte. 0xF7 data: the accepted flag
// (1 = written), the block as the sensor now holds it, the status byte
// ([ST] _setSickConfig checks byte 1 of the payload == 0x01).
//
// Memory: a std::array of kConfigBytes, inline. O(1).
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>

namespace nbvscout::sick {

inline constexpr std::size_t kConfigBytes = 34;
inline constexpr std::size_t kConfigAvailabilityOffset = 4;
inline constexpr std::uint8_t kAvailabilityRealTimeIndices = 0x02;
inline constexpr std::size_t kConfigMeasuringModeOffset = 5;
inline constexpr std::size_t kConfigUnitsOffset = 6;
inline constexpr std::uint8_t kConfigUnitsCentimetres = 0x00;
inline constexpr std::uint8_t kConfigUnitsMillimetres = 0x01;

using LmsConfiguration = std::array<std::uint8_t, kConfigBytes>;

}  // namespace nbvscout::sick
