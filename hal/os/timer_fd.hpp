// TimerFd: a periodic CLOCK_MONOTONIC timer as a file descriptor
// (timerfd_create(2)), the heartbeat of the onboard loop's poll().
//
// start() arms it with an absolute first expiry and a period
// (TFD_TIMER_ABSTIME), so releases stay on the grid first + k * period and
// never drift with the loop's own latency. read_expirations() is
// non-blocking: it returns how many periods elapsed since the last read (0 if
// none); more than 1 means the loop missed ticks, which the caller counts.
//
// Memory: the descriptor. Every call is one system call, O(1); nothing
// allocates or throws.
#pragma once

#include <cstdint>

namespace nbvscout::hal::os {

class TimerFd {
 public:
  enum class [[nodiscard]] Status : std::uint8_t { kOk, kNotOpen, kSystemError };

  TimerFd() noexcept = default;
  ~TimerFd();
  TimerFd(const TimerFd&) = delete;
  TimerFd& operator=(const TimerFd&) = delete;

  Status open() noexcept;
  void close() noexcept;
  // First expiry at first_expiry_ns (CLOCK_MONOTONIC), then every period_ns > 0.
  Status start(std::int64_t first_expiry_ns, std::int64_t period_ns) noexcept;
  Status stop() noexcept;
  // Periods elapsed since the last call (0: none yet); kSystemError leaves 0.
  Status read_expirations(std::uint64_t& expirations) noexcept;

  [[nodiscard]] int fd() const noexcept { return fd_; }
  [[nodiscard]] bool is_open() const noexcept { return fd_ >= 0; }
  [[nodiscard]] int last_error() const noexcept { return error_; }

 private:
  int fd_ = -1;
  int error_ = 0;
};

}  // namespace nbvscout::hal::os
