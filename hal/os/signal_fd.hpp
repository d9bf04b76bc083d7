// SignalFd: termination signals (SIGINT, SIGTERM) as a file descriptor
// (signalfd(2)), so the loop sees them in its poll() like any device and no
// handler has to set a global flag.
//
// open() blocks the signals in the calling thread (pthread_sigmask) and
// opens a non-blocking signalfd for them. Threads created afterwards inherit
// the mask, so call it before any thread starts, or a signal may be
// delivered to a thread that does not block it. read() returns the next
// pending signal number, or 0 when none is pending. close() (and the
// destructor) restore the signal mask that was in force before open().
//
// Memory: the descriptor and two signal sets (256 bytes). Every call is
// O(1), one or two system calls; nothing allocates or throws.
#pragma once

#include <signal.h>

#include <cstdint>
#include <initializer_list>

namespace nbvscout::hal::os {

class SignalFd {
 public:
  enum class [[nodiscard]] Status : std::uint8_t { kOk, kNotOpen, kSystemError };

  SignalFd() noexcept = default;
  ~SignalFd();
  SignalFd(const SignalFd&) = delete;
  SignalFd& operator=(const SignalFd&) = delete;

  Status open(std::initializer_list<int> signals) noexcept;
  void close() noexcept;
  // The next pending signal in `signal_number`, 0 if none.
  Status read(int& signal_number) noexcept;

  [[nodiscard]] int fd() const noexcept { return fd_; }
  [[nodiscard]] bool is_open() const noexcept { return fd_ >= 0; }
  [[nodiscard]] int last_error() const noexcept { return error_; }

 private:
  sigset_t previous_{};
  int fd_ = -1;
  int error_ = 0;
  bool masked_ = false;
};

}  // namespace nbvscout::hal::os
