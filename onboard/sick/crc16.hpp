// CRC-16 of the SICK LMS 2xx telegram (the "LMS variant").
//
// The sensor's manual gives it as: polynomial 0x8005, initial value 0, over
// every byte from STX to the last data (or status) byte. Each step first
// shifts the register left by one (XOR 0x8005 when the top bit was set) and
// then XORs in a 16-bit word made of the current byte (low) and the previous
// byte (high). It is not a textbook CRC-16, which is why it is written here.
//
// Complexity: O(n) in the byte count; no state beyond the call.
#pragma once

#include <cstdint>
#include <span>

namespace nbvscout::sick {

[[nodiscard]] constexpr std::uint16_t lms_crc16(std::span<const std::uint8_t> bytes) noexcept {
  std::uint16_t crc = 0;
  std::uint8_t previous = 0;
  for (const std::uint8_t current : bytes) {
    if ((crc & 0x8000U) != 0) {
      crc = static_cast<std::uint16_t>(((crc & 0x7FFFU) << 1U) ^ 0x8005U);
    } else {
      crc = static_cast<std::uint16_t>(crc << 1U);
    }
    crc ^= static_cast<std::uint16_t>(current | (previous << 8U));
    previous = current;
  }
  return crc;
}

}  // namespace nbvscout::sick
