// TcpListener: a non-blocking listening TCP socket; it owns the descriptor.
// Binding port 0 picks a free port (port() tells which), which is how the
// tests run side by side. accept() returns at once, with nothing if no
// connection is waiting; accepted sockets are non-blocking with TCP_NODELAY.
//
// Memory: the descriptor. One or two system calls per call.
#pragma once

#include <cstdint>
#include <optional>

#include "hal/net/net_status.hpp"
#include "hal/net/socket_address.hpp"
#include "hal/net/tcp_socket.hpp"

namespace nbvscout::hal::net {

class TcpListener {
 public:
  TcpListener() noexcept = default;
  TcpListener(const TcpListener&) = delete;
  TcpListener& operator=(const TcpListener&) = delete;
  ~TcpListener() { close(); }

  NetStatus listen(const SocketAddress& address, int backlog = 8) noexcept;
  [[nodiscard]] std::optional<TcpSocket> accept() noexcept;
  void close() noexcept;

  [[nodiscard]] std::uint16_t port() const noexcept { return port_; }
  [[nodiscard]] int fd() const noexcept { return fd_; }
  [[nodiscard]] int last_error() const noexcept { return error_; }

 private:
  int fd_ = -1;
  int error_ = 0;
  std::uint16_t port_ = 0;
};

}  // namespace nbvscout::hal::net
