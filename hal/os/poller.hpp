// Poller: the onboard loop's single wait, poll(2) over a fixed set of file
// descriptors (the timerfd, the signalfd, the serial port, the CAN socket and
// the link socket). The loop rebuilds the set at every wake-up, because the
// serial and link descriptors change when their devices reconnect; a
// descriptor of -1 is ignored (poll's rule), so a device that is away keeps
// its slot.
//
// poll is preferred over epoll here: the set is five descriptors that change
// at run time, and poll needs no registration calls to follow them.
//
// Memory: kMaxFds pollfd entries inline (64 bytes). wait() is one system
// call, O(descriptors); it is the only call in the loop that blocks, and only
// up to its time-out.
#pragma once

#include <poll.h>

#include <array>
#include <cstddef>
#include <cstdint>

namespace nbvscout::hal::os {

class Poller {
 public:
  static constexpr std::size_t kMaxFds = 8;
  enum class [[nodiscard]] Status : std::uint8_t { kReady, kTimeout, kInterrupted, kSystemError, kFull };

  void clear() noexcept { count_ = 0; }
  // Adds a descriptor (fd < 0 is kept and ignored); returns its slot in `slot`.
  Status add(int fd, short events, std::size_t& slot) noexcept;
  // Waits up to timeout_ms (-1: no limit) for any descriptor.
  Status wait(int timeout_ms) noexcept;
  [[nodiscard]] short revents(std::size_t slot) const noexcept {
    return slot < count_ ? fds_[slot].revents : static_cast<short>(0);
  }
  [[nodiscard]] bool readable(std::size_t slot) const noexcept {
    return (revents(slot) & (POLLIN | POLLHUP | POLLERR)) != 0;
  }
  [[nodiscard]] std::size_t size() const noexcept { return count_; }
  [[nodiscard]] int last_error() const noexcept { return error_; }

 private:
  std::array<pollfd, kMaxFds> fds_{};
  std::size_t count_ = 0;
  int error_ = 0;
};

}  // namespace nbvscout::hal::os
