// NonBlockingOutput: writes to the process's stderr (or another inherited
// descriptor) without ever waiting, for the real-time loop's log lines.
//
// Setting O_NONBLOCK on fd 2 itself would change the open file description
// the shell and any sibling share, so open() picks by what fd 2 is:
//   - a pipe, FIFO or terminal: a new open file description of the same
//     pipe or tty, opened O_NONBLOCK through /proc/self/fd/2, so a full
//     pipe or a stopped terminal gives EAGAIN instead of a wait; if /proc is
//     not there, fd 2 itself, written only when poll(0) says POLLOUT (a pipe
//     then takes PIPE_BUF bytes at once);
//   - a socket (systemd's journal stream): send(MSG_DONTWAIT);
//   - a regular file or anything else: write(2) on fd 2, which does not
//     wait for a reader (and keeps the shell's offset and O_APPEND).
// write() returns how many bytes went out now (0: try later); a line the
// caller keeps is retried on its next call.
//
// Memory: one descriptor. open() is start-up only; write() is one or two
// system calls, O(bytes), never allocates, throws or blocks.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>

namespace nbvscout::hal::os {

class NonBlockingOutput {
 public:
  enum class Kind : std::uint8_t { kClosed, kReopened, kPolled, kSocket, kFile };

  NonBlockingOutput() noexcept = default;
  ~NonBlockingOutput();
  NonBlockingOutput(const NonBlockingOutput&) = delete;
  NonBlockingOutput& operator=(const NonBlockingOutput&) = delete;

  // Prepares writing to `fd` (default: stderr). False if fd is not open.
  [[nodiscard]] bool open(int fd = 2) noexcept;
  void close() noexcept;
  // Bytes of `bytes` written now (0 when the output would block or failed).
  [[nodiscard]] std::size_t write(std::span<const char> bytes) noexcept;

  [[nodiscard]] Kind kind() const noexcept { return kind_; }

 private:
  int fd_ = -1;
  bool own_ = false;
  Kind kind_ = Kind::kClosed;
};

}  // namespace nbvscout::hal::os
