#include "hal/net/tcp_socket.hpp"

#include <netinet/tcp.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <utility>

namespace nbvscout::hal::net {

TcpSocket::TcpSocket(TcpSocket&& other) noexcept
    : fd_(std::exchange(other.fd_, -1)), error_(other.error_) {}

TcpSocket& TcpSocket::operator=(TcpSocket&& other) noexcept {
  if (this != &other) {
    close();
    fd_ = std::exchange(other.fd_, -1);
    error_ = other.error_;
  }
  return *this;
}

NetStatus TcpSocket::connect(const SocketAddress& address) noexcept {
  close();
  fd_ = ::socket(address.family(), SOCK_STREAM | SOCK_NONBLOCK | SOCK_CLOEXEC, IPPROTO_TCP);
  if (fd_ < 0) {
    error_ = errno;
    return NetStatus::kError;
  }
  const int one = 1;
  (void)::setsockopt(fd_, IPPROTO_TCP, TCP_NODELAY, &one, sizeof one);
  if (::connect(fd_, address.get(), address.length()) == 0) return NetStatus::kOk;
  if (errno == EINPROGRESS || errno == EINTR) return NetStatus::kInProgress;
  error_ = errno;
  close();
  return NetStatus::kError;
}

NetStatus TcpSocket::finish_connect() noexcept {
  if (fd_ < 0) return NetStatus::kError;
  pollfd p{fd_, POLLOUT, 0};
  const int n = ::poll(&p, 1, 0);
  if (n == 0) return NetStatus::kInProgress;
  if (n < 0) {
    if (errno == EINTR) return NetStatus::kInProgress;
    error_ = errno;
    return NetStatus::kError;
  }
  int err = 0;
  socklen_t len = sizeof err;
  if (::getsockopt(fd_, SOL_SOCKET, SO_ERROR, &err, &len) != 0) err = errno;
  if (err != 0) {
    error_ = err;
    return NetStatus::kError;
  }
  return NetStatus::kOk;
}

IoResult TcpSocket::read(std::span<std::uint8_t> out) noexcept {
  if (fd_ < 0) return {NetStatus::kError, 0};
  while (true) {
    const ssize_t n = ::recv(fd_, out.data(), out.size(), 0);
    if (n > 0) return {NetStatus::kOk, static_cast<std::size_t>(n)};
    if (n == 0) return {NetStatus::kClosed, 0};
    if (errno == EINTR) continue;
    if (errno == EAGAIN || errno == EWOULDBLOCK) return {NetStatus::kWouldBlock, 0};
    error_ = errno;
    return {NetStatus::kError, 0};
  }
}

IoResult TcpSocket::write(std::span<const std::uint8_t> data) noexcept {
  if (fd_ < 0) return {NetStatus::kError, 0};
  if (data.empty()) return {NetStatus::kOk, 0};
  while (true) {
    const ssize_t n = ::send(fd_, data.data(), data.size(), MSG_NOSIGNAL);
    if (n >= 0) return {NetStatus::kOk, static_cast<std::size_t>(n)};
    if (errno == EINTR) continue;
    if (errno == EAGAIN || errno == EWOULDBLOCK) return {NetStatus::kWouldBlock, 0};
    error_ = errno;
    return {NetStatus::kError, 0};
  }
}

void TcpSocket::close() noexcept {
  if (fd_ >= 0) ::close(fd_);
  fd_ = -1;
}

void TcpSocket::abort() noexcept {
  if (fd_ < 0) return;
  const linger l{1, 0};
  (void)::setsockopt(fd_, SOL_SOCKET, SO_LINGER, &l, sizeof l);
  close();
}

}  // namespace nbvscout::hal::net
