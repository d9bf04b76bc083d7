#include "hal/os/poller.hpp"

#include <cerrno>

namespace nbvscout::hal::os {

Poller::Status Poller::add(int fd, short events, std::size_t& slot) noexcept {
  if (count_ == kMaxFds) return Status::kFull;
  fds_[count_] = pollfd{fd, events, 0};
  slot = count_++;
  return Status::kReady;
}

Poller::Status Poller::wait(int timeout_ms) noexcept {
  for (std::size_t i = 0; i < count_; ++i) fds_[i].revents = 0;
  const int n = ::poll(fds_.data(), static_cast<nfds_t>(count_), timeout_ms);
  if (n > 0) return Status::kReady;
  if (n == 0) return Status::kTimeout;
  error_ = errno;
  return errno == EINTR ? Status::kInterrupted : Status::kSystemError;
}

}  // namespace nbvscout::hal::os
