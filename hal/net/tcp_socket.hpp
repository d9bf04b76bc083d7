// TcpSocket: one non-blocking TCP connection; it owns the file descriptor.
//
// Every call returns at once: connect() starts the handshake (kInProgress),
// finish_connect() checks it with a zero-timeout poll and SO_ERROR, read()
// and write() move what the kernel has or takes now (kWouldBlock
// otherwise). Sends use MSG_NOSIGNAL, so a dead peer is an error, not a
// SIGPIPE. TCP_NODELAY is set: link frames are small and latency matters
// more than the few bytes Nagle would save. abort() closes with SO_LINGER 0
// (a TCP reset), which tests use to cut a link abruptly.
//
// Memory: the descriptor and the last errno. Each call is one or two
// system calls, O(bytes moved).
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>

#include "hal/net/net_status.hpp"
#include "hal/net/socket_address.hpp"

namespace nbvscout::hal::net {

class TcpSocket {
 public:
  TcpSocket() noexcept = default;
  explicit TcpSocket(int fd) noexcept : fd_(fd) {}  // takes ownership of a connected socket
  TcpSocket(const TcpSocket&) = delete;
  TcpSocket& operator=(const TcpSocket&) = delete;
  TcpSocket(TcpSocket&& other) noexcept;
  TcpSocket& operator=(TcpSocket&& other) noexcept;
  ~TcpSocket() { close(); }

  NetStatus connect(const SocketAddress& address) noexcept;
  NetStatus finish_connect() noexcept;
  IoResult read(std::span<std::uint8_t> out) noexcept;
  IoResult write(std::span<const std::uint8_t> data) noexcept;
  void close() noexcept;
  void abort() noexcept;

  [[nodiscard]] bool is_open() const noexcept { return fd_ >= 0; }
  [[nodiscard]] int fd() const noexcept { return fd_; }
  [[nodiscard]] int last_error() const noexcept { return error_; }

 private:
  int fd_ = -1;
  int error_ = 0;
};

}  // namespace nbvscout::hal::net
