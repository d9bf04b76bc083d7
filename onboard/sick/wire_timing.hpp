// The LMS 2xx link's wire timing (its baud rates and their mode bytes are in
// lms_commands.hpp; hal/serial maps a baud rate to the port's setting).
//
// The LMS talks 8N1, which puts 10 bits on the wire per byte (start, 8 data,
// stop), so a byte takes 10 / baud seconds; the emulator paces its output by
// this and the session sizes its reply time-outs by it. Memory: none. O(1)
// per call.
#pragma once

#include <cstddef>
#include <cstdint>

namespace nbvscout::sick {

inline constexpr std::uint32_t kBitsPerByte8N1 = 10;

// Seconds the wire needs for `bytes` bytes at `baud` (8N1).
[[nodiscard]] constexpr double wire_seconds(std::size_t bytes, std::uint32_t baud) noexcept {
  return baud == 0 ? 0.0
                   : static_cast<double>(bytes) * kBitsPerByte8N1 / static_cast<double>(baud);
}

}  // namespace nbvscout::sick
