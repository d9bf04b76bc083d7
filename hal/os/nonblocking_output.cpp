#include "hal/os/nonblocking_output.hpp"

#include <fcntl.h>
#include <poll.h>
#include <sys/socket.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <climits>
#include <cstdio>

namespace nbvscout::hal::os {

NonBlockingOutput::~NonBlockingOutput() { close(); }

bool NonBlockingOutput::open(int fd) noexcept {
  close();
  struct stat st {};
  if (::fstat(fd, &st) != 0) return false;
  fd_ = fd;
  if (S_ISSOCK(st.st_mode)) {
    kind_ = Kind::kSocket;
  } else if (S_ISFIFO(st.st_mode) || S_ISCHR(st.st_mode)) {
    char path[32];
    std::snprintf(path, sizeof path, "/proc/self/fd/%d", fd);
    const int own = ::open(path, O_WRONLY | O_NONBLOCK | O_NOCTTY | O_CLOEXEC);
    if (own >= 0) {
      fd_ = own;
      own_ = true;
      kind_ = Kind::kReopened;
    } else {
      kind_ = Kind::kPolled;
    }
  } else {
    kind_ = Kind::kFile;
  }
  return true;
}

void NonBlockingOutput::close() noexcept {
  if (own_ && fd_ >= 0) ::close(fd_);
  fd_ = -1;
  own_ = false;
  kind_ = Kind::kClosed;
}

std::size_t NonBlockingOutput::write(std::span<const char> bytes) noexcept {
  if (fd_ < 0 || bytes.empty()) return 0;
  ssize_t n = -1;
  switch (kind_) {
    case Kind::kClosed:
      return 0;
    case Kind::kSocket:
      n = ::send(fd_, bytes.data(), bytes.size(), MSG_DONTWAIT | MSG_NOSIGNAL);
      break;
    case Kind::kPolled: {
      pollfd p{fd_, POLLOUT, 0};
      if (::poll(&p, 1, 0) != 1 || (p.revents & POLLOUT) == 0) return 0;
      n = ::write(fd_, bytes.data(), bytes.size() > PIPE_BUF ? PIPE_BUF : bytes.size());
      break;
    }
    case Kind::kReopened:
    case Kind::kFile:
      n = ::write(fd_, bytes.data(), bytes.size());
      break;
  }
  return n > 0 ? static_cast<std::size_t>(n) : 0;
}

}  // namespace nbvscout::hal::os
