#include "hal/os/signal_fd.hpp"

#include <pthread.h>
#include <sys/signalfd.h>
#include <unistd.h>

#include <cerrno>

namespace nbvscout::hal::os {

SignalFd::~SignalFd() { close(); }

SignalFd::Status SignalFd::open(std::initializer_list<int> signals) noexcept {
  close();
  sigset_t mask;
  sigemptyset(&mask);
  for (const int s : signals) sigaddset(&mask, s);
  const int rc = ::pthread_sigmask(SIG_BLOCK, &mask, &previous_);
  if (rc != 0) {
    error_ = rc;
    return Status::kSystemError;
  }
  masked_ = true;
  fd_ = ::signalfd(-1, &mask, SFD_NONBLOCK | SFD_CLOEXEC);
  if (fd_ < 0) {
    error_ = errno;
    close();
    return Status::kSystemError;
  }
  return Status::kOk;
}

void SignalFd::close() noexcept {
  if (fd_ >= 0) ::close(fd_);
  fd_ = -1;
  if (masked_) (void)::pthread_sigmask(SIG_SETMASK, &previous_, nullptr);
  masked_ = false;
}

SignalFd::Status SignalFd::read(int& signal_number) noexcept {
  signal_number = 0;
  if (fd_ < 0) return Status::kNotOpen;
  signalfd_siginfo info{};
  const ssize_t n = ::read(fd_, &info, sizeof(info));
  if (n == static_cast<ssize_t>(sizeof(info))) {
    signal_number = static_cast<int>(info.ssi_signo);
    return Status::kOk;
  }
  if (n < 0 && (errno == EAGAIN || errno == EINTR)) return Status::kOk;
  error_ = n < 0 ? errno : EIO;
  return Status::kSystemError;
}

}  // namespace nbvscout::hal::os
