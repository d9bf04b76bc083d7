// The PID text of lock files: HDB UUCP style, ten ASCII digits right-aligned
// in spaces and a newline ("%10d\n", 11 bytes), which minicom, cu and
// lockdev also write, so their locks and ours exclude each other.
// parse_pid() takes the same, with any leading spaces and trailing
// whitespace.
//
// Header-only, no allocation, O(1).
#pragma once

#include <sys/types.h>

#include <array>
#include <cstdio>
#include <string_view>

namespace nbvscout::hal::os {

inline constexpr std::size_t kPidTextBytes = 11;

// "%10d\n" of `pid`.
[[nodiscard]] inline std::array<char, kPidTextBytes + 1> format_pid(pid_t pid) noexcept {
  std::array<char, kPidTextBytes + 1> text{};
  std::snprintf(text.data(), text.size(), "%10d\n", static_cast<int>(pid));
  return text;
}

// The PID in `text`, or 0 if it is not a positive decimal number.
[[nodiscard]] inline pid_t parse_pid(std::string_view text) noexcept {
  std::size_t i = 0;
  while (i < text.size() && text[i] == ' ') ++i;
  long value = 0;
  std::size_t digits = 0;
  for (; i < text.size() && text[i] >= '0' && text[i] <= '9'; ++i, ++digits) {
    if (digits >= 10) return 0;
    value = value * 10 + (text[i] - '0');
  }
  for (; i < text.size(); ++i) {
    if (text[i] != '\n' && text[i] != ' ' && text[i] != '\r' && text[i] != '\t') return 0;
  }
  if (digits == 0 || value <= 0 || value > 0x7fffffffL) return 0;
  return static_cast<pid_t>(value);
}

}  // namespace nbvscout::hal::os
