// The outcome of a non-blocking socket call. Calls that fail keep errno in
// the socket (last_error()) for the message; nothing here throws. O(1).
#pragma once

#include <cstddef>
#include <cstdint>
#include <string_view>

namespace nbvscout::hal::net {

enum class [[nodiscard]] NetStatus : std::uint8_t {
  kOk,
  kInProgress,  // non-blocking connect under way
  kWouldBlock,  // nothing to read / no room to write now
  kClosed,      // the peer closed the connection
  kError,       // see last_error()
};

[[nodiscard]] constexpr std::string_view describe(NetStatus s) noexcept {
  switch (s) {
    case NetStatus::kOk:
      return "ok";
    case NetStatus::kInProgress:
      return "in progress";
    case NetStatus::kWouldBlock:
      return "would block";
    case NetStatus::kClosed:
      return "closed by peer";
    case NetStatus::kError:
      return "socket error";
  }
  return "unknown";
}

struct [[nodiscard]] IoResult {
  NetStatus status = NetStatus::kOk;
  std::size_t bytes = 0;
};

}  // namespace nbvscout::hal::net
