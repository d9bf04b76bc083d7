#include "hal/os/timer_fd.hpp"

#include <sys/timerfd.h>
#include <unistd.h>

#include <cerrno>

namespace nbvscout::hal::os {

namespace {

timespec to_timespec(std::int64_t ns) noexcept {
  timespec ts{};
  ts.tv_sec = static_cast<time_t>(ns / 1'000'000'000);
  ts.tv_nsec = static_cast<long>(ns % 1'000'000'000);
  return ts;
}

}  // namespace

TimerFd::~TimerFd() { close(); }

TimerFd::Status TimerFd::open() noexcept {
  close();
  fd_ = ::timerfd_create(CLOCK_MONOTONIC, TFD_NONBLOCK | TFD_CLOEXEC);
  if (fd_ < 0) {
    error_ = errno;
    return Status::kSystemError;
  }
  return Status::kOk;
}

void TimerFd::close() noexcept {
  if (fd_ >= 0) ::close(fd_);
  fd_ = -1;
}

TimerFd::Status TimerFd::start(std::int64_t first_expiry_ns, std::int64_t period_ns) noexcept {
  if (fd_ < 0) return Status::kNotOpen;
  if (period_ns <= 0 || first_expiry_ns <= 0) {
    error_ = EINVAL;
    return Status::kSystemError;
  }
  itimerspec spec{};
  spec.it_value = to_timespec(first_expiry_ns);
  spec.it_interval = to_timespec(period_ns);
  if (::timerfd_settime(fd_, TFD_TIMER_ABSTIME, &spec, nullptr) != 0) {
    error_ = errno;
    return Status::kSystemError;
  }
  return Status::kOk;
}

TimerFd::Status TimerFd::stop() noexcept {
  if (fd_ < 0) return Status::kNotOpen;
  const itimerspec spec{};
  if (::timerfd_settime(fd_, 0, &spec, nullptr) != 0) {
    error_ = errno;
    return Status::kSystemError;
  }
  return Status::kOk;
}

TimerFd::Status TimerFd::read_expirations(std::uint64_t& expirations) noexcept {
  expirations = 0;
  if (fd_ < 0) return Status::kNotOpen;
  std::uint64_t count = 0;
  const ssize_t n = ::read(fd_, &count, sizeof(count));
  if (n == static_cast<ssize_t>(sizeof(count))) {
    expirations = count;
    return Status::kOk;
  }
  if (n < 0 && (errno == EAGAIN || errno == EINTR)) return Status::kOk;
  error_ = n < 0 ? errno : EIO;
  return Status::kSystemError;
}

}  // namespace nbvscout::hal::os
