// The LMS 2xx status reply (0xB1), error reply (0xB2) and the status byte
// that ends every reply: their layouts, a decoder the driver uses and an
// encoder the emulator uses, so that both read the same offsets.
//
// Sources. [TL] SICK, "Telegrams for configuring and operating the LMS2xx
// laser measurement systems", firmware V2.30/X1.27, 8007954/Q501,
// 2006-08-01; its tables are cited as public notes on it quote them (the
// PDF itself was not read here). [ST] sicktoolbox, the reference LMS 2xx
// driver (github ros-drivers/sicktoolbox at 9ad2fbf), SickLMS2xx.cc:
// _getSickStatus, _getSickErrors, _testSickBaud. sicktoolbox counts offsets
// in the payload, whose byte 0 is the reply code; the offsets below count
// from the first data byte after it (sicktoolbox offset - 1).
//
// 0xB1 (reply to 0x31): kStatusReplyData = 152 data bytes, then the status
// byte ([TL] Table 7-34 gives 152; its Table 7-33 sums to 146, and [ST]'s
// offsets agree with 152):
//   0-6 system software version, ASCII [ST]; 7 operating mode (the 0x20 mode
//   byte: 0x00 installation, 0x24 continuous, 0x25 values on request, ...)
//   [ST][TL]; 8 device status, 0 = OK, non-zero = error [ST][TL]; 17 variant
//   (0 = standard LMS 2xx type 6) [ST]; 18-33 pollution values, 34-41
//   reference pollution, 42-57 and 58-65 their calibration values [ST];
//   66-67 motor revolutions (u16) [ST]; 101 measuring mode (as configuration
//   byte 5) [ST][TL]; 106-107 scan angle in degrees (u16) [ST][TL]; 108-109
//   angular resolution in 1/100 degree (u16) [ST][TL]; 110 restart mode,
//   111-112 restart time (u16) [ST]; 115-116 the active baud rate as a word
//   (0x8067 9600, 0x8033 19200, 0x8019 38400, 0x8001 500000: [TL] p56) [ST];
//   118 permanent baud rate flag [ST][TL]; 119 address [ST][TL]; 120 active
//   field set [ST]; 121 measuring units (0 cm, 1 mm) [ST][TL]; 122 laser
//   mode [ST]; 123-129 boot PROM software version, ASCII [ST]. Other bytes
//   are calibration and signal values this code neither reads nor invents
//   (the emulator sends 0).
//
// 0xB2 (reply to 0x32, "request for error telegram"): pairs of (error type,
// error number), then the status byte; no errors is the status byte alone
// [ST] _getSickErrors ((payload length - 2) / 2 errors). The meaning of the
// type and number bytes is not decoded: they are logged as they come.
// sicktoolbox probes each baud rate with this request [ST] _testSickBaud.
//
// The status byte at the end of every reply ([TL] section 8, p106): bits 0-2
// the severity (0 OK, 1 info, 2 warning, 3 error, 4 fatal error; 5-7 are
// not used); bits 3-4 the kind of device that sends it; bit 5 restart
// (a field restart is pending); bit 6 implausible measured values; bit 7
// pollution. A sound LMS 200 sends 0x10: [TL] Table 7-20's complete 0xA0
// reply, 02 80 03 00 A0 00 10 16 0A, ends in it.
//
// Memory: LmsStatus is 40 bytes; the codecs use caller storage only. O(n).
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <span>

#include "onboard/sick/lms_commands.hpp"

namespace nbvscout::sick {

namespace status_offset {
inline constexpr std::size_t kSoftwareVersion = 0;  // 7 bytes
inline constexpr std::size_t kOperatingMode = 7;
inline constexpr std::size_t kDeviceStatus = 8;
inline constexpr std::size_t kVariant = 17;
inline constexpr std::size_t kMotorRevolutions = 66;
inline constexpr std::size_t kMeasuringMode = 101;
inline constexpr std::size_t kScanAngle = 106;
inline constexpr std::size_t kScanResolution = 108;
inline constexpr std::size_t kRestartMode = 110;
inline constexpr std::size_t kRestartTime = 111;
inline constexpr std::size_t kBaudWord = 115;
inline constexpr std::size_t kPermanentBaud = 118;
inline constexpr std::size_t kAddress = 119;
inline constexpr std::size_t kFieldSet = 120;
inline constexpr std::size_t kUnits = 121;
inline constexpr std::size_t kLaserMode = 122;
inline constexpr std::size_t kPromVersion = 123;  // 7 bytes
}  // namespace status_offset

inline constexpr std::size_t kVersionChars = 7;
// The variant byte (status_offset::kVariant): 0 the standard LMS 2xx type 6,
// 1 a special LMS211-/221-S19/-S20 [ST] (sick_lms_2xx_variant_t).
inline constexpr std::uint8_t kVariantStandard = 0x00;
inline constexpr std::uint8_t kStatusByteOk = 0x10;  // what a sound LMS 200 sends

struct LmsStatus {
  std::array<char, kVersionChars> software_version{};
  std::uint8_t operating_mode = 0;
  std::uint8_t device_status = 0;  // 0 = OK
  std::uint8_t variant = 0;
  std::uint16_t motor_revolutions = 0;
  std::uint8_t measuring_mode = 0;
  std::uint16_t angle_deg = 0;
  std::uint16_t resolution_cdeg = 0;
  std::uint8_t restart_mode = 0;
  std::uint16_t restart_time = 0;
  std::uint16_t baud_word = 0;
  std::uint8_t permanent_baud = 0;
  std::uint8_t address = 0;
  std::uint8_t field_set = 0;
  std::uint8_t units = 0;  // 0 cm, 1 mm (configuration byte 6)
  std::uint8_t laser_mode = 0;
  std::array<char, kVersionChars> prom_version{};
  std::uint8_t telegram_status = 0;  // the reply's status byte
};

// Decodes a 0xB1 reply's data (status block and status byte). False if the
// data are not kStatusReplyData + 1 bytes long.
[[nodiscard]] bool decode_status_block(std::span<const std::uint8_t> data, LmsStatus& out) noexcept;
// Writes the kStatusReplyData bytes of a status block (no status byte);
// bytes without a field in LmsStatus are 0. False if `out` is too small.
[[nodiscard]] bool encode_status_block(const LmsStatus& status, std::span<std::uint8_t> out) noexcept;

// The 0xB1 baud-rate word of `baud`, 0 if it has none.
[[nodiscard]] constexpr std::uint16_t status_baud_word(std::uint32_t baud) noexcept {
  switch (baud) {
    case 9600:
      return 0x8067;
    case 19200:
      return 0x8033;
    case 38400:
      return 0x8019;
    case 500000:
      return 0x8001;
    default:
      return 0;
  }
}

struct LmsError {
  std::uint8_t type = 0;
  std::uint8_t number = 0;
};

// Decodes a 0xB2 reply's data into `out`. Returns the number of errors the
// sensor listed (those beyond out.size() are counted, not stored), or -1 if
// the data are not pairs followed by the status byte.
[[nodiscard]] int decode_errors(std::span<const std::uint8_t> data, std::span<LmsError> out) noexcept;

// The status byte's fields ([TL] section 8).
enum class Severity : std::uint8_t { kOk = 0, kInfo = 1, kWarning = 2, kError = 3, kFatal = 4 };
[[nodiscard]] constexpr Severity severity(std::uint8_t status_byte) noexcept {
  const auto s = static_cast<std::uint8_t>(status_byte & 0x07U);
  return s > 4 ? Severity::kFatal : static_cast<Severity>(s);
}
[[nodiscard]] constexpr bool restart_pending(std::uint8_t s) noexcept { return (s & 0x20U) != 0; }
[[nodiscard]] constexpr bool implausible_values(std::uint8_t s) noexcept { return (s & 0x40U) != 0; }
[[nodiscard]] constexpr bool pollution(std::uint8_t s) noexcept { return (s & 0x80U) != 0; }
// No warning or worse, no implausible values, no pollution.
[[nodiscard]] constexpr bool status_byte_healthy(std::uint8_t s) noexcept {
  return static_cast<std::uint8_t>(severity(s)) < static_cast<std::uint8_t>(Severity::kWarning) &&
         !implausible_values(s) && !pollution(s);
}

}  // namespace nbvscout::sick
