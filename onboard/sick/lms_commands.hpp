// Host-to-LMS request telegrams of the start-up sequence and the streaming
// modes, and the facts about their replies that the driver and the emulator
// both rely on. Sources ([TL] the SICK telegram listing, [ST] sicktoolbox,
// as lms_status.hpp names them); each reply layout is written down once:
//
//   0x31 status            -> 0xB1, the status block: lms_status.hpp
//   0x32 errors            -> 0xB2, (type, number) pairs: lms_status.hpp
//   0x3A type              -> 0xBA, the type string ("LMS200;30106", ...)
//   0x20 mode [parameters] -> 0xA0, one result byte (0 = done, 1 = refused,
//                             2 = wrong password / not possible), status
//                             [ST] _switchSickOperatingMode, [TL] Table 7-20
//   0x3B angle, resolution -> 0xBB, accepted flag (1), angle, resolution,
//                             status [ST] SetSickVariant, [TL] section 7.16
//   0x74 read configuration  -> 0xF4, the configuration block:
//   0x77 write configuration -> 0xF7, accepted flag (1), the block, status:
//                             lms_configuration.hpp
//   streamed measured values 0xB0 / 0xB6 / 0xB7 / 0xBF: measured_values.hpp
// The 0x20 modes used: 0x00 + "SICK_LMS" installation, 0x24 all values
// continuously (0xB0), 0x25 values on request (stops streaming), 0x26 n
// the mean of n scans (0xB6), 0x27 start stop the values start..stop
// (0xB7), 0x28 n start stop their mean of n scans (0xBF); start and stop are
// 1-based beam indices as u16, 1 <= start <= stop <= beams [ST]
// _setSickOpModeMonitorStreamValuesSubrange; n is 2..250 [ST].
// After each valid request the LMS sends ACK (0x06) before its reply; a
// request with a bad CRC or an unknown command gets NAK (0x15).
// Angles are in degrees (100 or 180), resolutions in 1/100 degree (25, 50,
// 100), both as u16 little endian. The baud-rate modes (0x40/0x42/0x48) are
// answered at the old rate and take effect after the reply.
//
// Memory: each encoder writes one telegram (at most kMaxRequestBytes) into the
// caller's span and returns its length, 0 if the span is too small. O(n).
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>

#include "onboard/sick/telegram.hpp"

namespace nbvscout::sick {

inline constexpr std::size_t kMaxRequestBytes = 48;
inline constexpr std::size_t kStatusReplyData = 152;  // 0xB1 data before the status byte
inline constexpr std::size_t kTypeReplyData = 20;     // 0xBA type string, space padded
inline constexpr char kInstallationPassword[] = "SICK_LMS";

namespace reply {
inline constexpr std::uint8_t kModeChange = 0xA0;
inline constexpr std::uint8_t kStatus = 0xB1;
inline constexpr std::uint8_t kErrors = 0xB2;
inline constexpr std::uint8_t kType = 0xBA;
inline constexpr std::uint8_t kVariant = 0xBB;
inline constexpr std::uint8_t kConfiguration = 0xF4;
inline constexpr std::uint8_t kConfigurationWritten = 0xF7;
}  // namespace reply

// Result byte of a 0xA0 reply.
inline constexpr std::uint8_t kModeChangeDone = 0x00;

[[nodiscard]] std::size_t encode_status_request(std::span<std::uint8_t> out) noexcept;
[[nodiscard]] std::size_t encode_error_request(std::span<std::uint8_t> out) noexcept;
[[nodiscard]] std::size_t encode_type_request(std::span<std::uint8_t> out) noexcept;
// 0x20 with a mode byte (no password): stop, continuous, the baud rates.
[[nodiscard]] std::size_t encode_mode(std::uint8_t mode_byte, std::span<std::uint8_t> out) noexcept;
// 0x20 0x00 "SICK_LMS".
[[nodiscard]] std::size_t encode_installation_mode(std::span<std::uint8_t> out) noexcept;
// 0x20 0x26 n: continuous output of the mean of n scans (0xB6), 2 <= n <= 250.
[[nodiscard]] std::size_t encode_mean_values_mode(std::uint8_t scans, std::span<std::uint8_t> out) noexcept;
// 0x20 0x27 start stop: continuous output of beams start..stop (0xB7).
[[nodiscard]] std::size_t encode_subrange_mode(std::uint16_t start, std::uint16_t stop,
                                               std::span<std::uint8_t> out) noexcept;
// 0x20 0x28 n start stop: continuous mean of n scans of beams start..stop (0xBF).
[[nodiscard]] std::size_t encode_mean_subrange_mode(std::uint8_t scans, std::uint16_t start, std::uint16_t stop,
                                                    std::span<std::uint8_t> out) noexcept;
// 0x3B angle (deg) resolution (1/100 deg).
[[nodiscard]] std::size_t encode_variant(std::uint16_t angle_deg, std::uint16_t resolution_cdeg,
                                         std::span<std::uint8_t> out) noexcept;
[[nodiscard]] std::size_t encode_read_configuration(std::span<std::uint8_t> out) noexcept;
[[nodiscard]] std::size_t encode_write_configuration(std::span<const std::uint8_t> config,
                                                     std::span<std::uint8_t> out) noexcept;

// The 0x20 mode byte that switches the LMS to `baud`, 0 if it has none.
[[nodiscard]] constexpr std::uint8_t baud_mode_byte(std::uint32_t baud) noexcept {
  switch (baud) {
    case 9600:
      return mode::kBaud9600;
    case 38400:
      return mode::kBaud38400;
    case 500000:
      return mode::kBaud500000;
    default:
      return 0;
  }
}
[[nodiscard]] constexpr std::uint32_t baud_of_mode_byte(std::uint8_t m) noexcept {
  switch (m) {
    case mode::kBaud9600:
      return 9600;
    case mode::kBaud38400:
      return 38400;
    case mode::kBaud500000:
      return 500000;
    default:
      return 0;
  }
}

}  // namespace nbvscout::sick
