// SocketAddress: a numeric IPv4 or IPv6 address and a TCP port.
//
// Only numeric addresses (inet_pton): a DNS lookup would block the robot's
// loop for seconds when the radio is down, so names are not accepted.
//
// Memory: one sockaddr_storage (128 bytes). parse() is O(length of host).
#pragma once

#include <netinet/in.h>
#include <sys/socket.h>

#include <cstdint>
#include <optional>
#include <string_view>

namespace nbvscout::hal::net {

class SocketAddress {
 public:
  [[nodiscard]] static std::optional<SocketAddress> parse(std::string_view host, std::uint16_t port) noexcept;

  [[nodiscard]] const sockaddr* get() const noexcept { return reinterpret_cast<const sockaddr*>(&storage_); }
  [[nodiscard]] socklen_t length() const noexcept { return length_; }
  [[nodiscard]] int family() const noexcept { return storage_.ss_family; }

 private:
  sockaddr_storage storage_{};
  socklen_t length_ = 0;
};

}  // namespace nbvscout::hal::net
