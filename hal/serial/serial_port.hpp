// SerialPort: a serial device over LibSerial (Debian libserial-dev 1.0),
// the thin PX4-style driver half that owns the file descriptor and stamps
// every read; the protocol state machines only ever see bytes and times.
//
// open() sets raw 8N1, no flow control, at 9600, 19200, 38400 or 500000
// baud (LibSerial sets BAUD_500000 on real UARTs and on pseudo-terminals
// alike), and TIOCEXCL (LibSerial's Open() sets it too): while the port is
// open no other process opens the tty (EBUSY; CAP_SYS_ADMIN bypasses it),
// which with the lock file (uucp_lock.hpp) keeps a second program off the
// device. close() clears it first (TIOCNXCL): a pseudo-terminal keeps the
// flag while its master is open, which refused the reopen after a close. set_baud() changes it at run time. read() never blocks: it reads
// only what FIONREAD says is there, with read(2) on LibSerial's descriptor
// (LibSerial's Read() sleeps 100 us each time the tty returns less than
// asked), and samples CLOCK_MONOTONIC *before* the read, so the stamp is
// never later than the bytes' arrival. It does not poll(2) the tty: Linux's
// n_tty poll waits for the tty's flip-buffer worker (a SCHED_OTHER kernel
// thread) whenever fewer than VMIN bytes are in, which stalled a SCHED_FIFO
// loop for up to a second under CPU load (tests/onboard/app/deadline_test.cpp);
// a hang-up shows as FIONREAD failing with EIO. write() is bounded: at
// most kMaxWriteBytes per call, and only when the output queue (TIOCOUTQ)
// has room for it now. A vanished device (hang-up, EIO) closes the port and reports
// kHangup; the caller reopens by path when it reappears.
//
// LibSerial reports errors by exception. Every call into it is wrapped
// here and turned into a SerialStatus, so nothing escapes into the loop.
// LibSerial's Close() restores the saved termios first and throws on a
// hung-up tty, which its destructor would turn into std::terminate; close()
// therefore first swaps a spare pseudo-terminal onto the dead descriptor
// (dup2) so that the restore succeeds and the fd is released; only if even
// that fails is LibSerial's object (about 100 bytes) left unfreed.
//
// Memory: a write buffer of kMaxWriteBytes reserved at construction; LibSerial's own object is created by open(). open() and
// close() allocate (LibSerial's pimpl, the path string); read(), write(),
// set_baud(), set_wake_threshold() and wait_readable() never do. Each call is O(bytes moved).
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace LibSerial {
class SerialPort;
}

namespace nbvscout::hal::serial {

enum class [[nodiscard]] SerialStatus : std::uint8_t {
  kOk,
  kNoData,        // read: nothing waiting; wait_readable: timed out
  kNotOpen,       // the port is closed (never opened, or closed after a hang-up)
  kOpenFailed,    // the device path does not exist or is not a tty
  kBadBaud,       // not one of the supported rates
  kHangup,        // the device vanished; the port is now closed
  kIoError,       // any other error from the device; the port is now closed
  kTooLong,       // write of more than kMaxWriteBytes
  kWouldBlock,    // write: the device does not take output right now
};

[[nodiscard]] const char* describe(SerialStatus s) noexcept;

struct ReadResult {
  SerialStatus status = SerialStatus::kNotOpen;
  std::size_t bytes = 0;       // bytes written into the caller's span
  std::int64_t stamp_ns = 0;   // CLOCK_MONOTONIC, sampled before the read
};

class SerialPort {
 public:
  static constexpr std::size_t kReadChunk = 4096;
  static constexpr std::size_t kMaxWriteBytes = 1024;

  SerialPort();
  ~SerialPort();
  SerialPort(const SerialPort&) = delete;
  SerialPort& operator=(const SerialPort&) = delete;

  // Opens `path` raw 8N1 at `baud`. Closes a port already open first.
  SerialStatus open(std::string_view path, std::uint32_t baud);
  void close() noexcept;
  SerialStatus set_baud(std::uint32_t baud) noexcept;
  // Drops bytes received but not yet read.
  SerialStatus flush_input() noexcept;
  // termios VMIN (1..255): wait_readable() (poll) reports input only once
  // this many bytes are waiting, so a driver that knows how many bytes its
  // frame still needs wakes once, when the last one arrives. read() stays
  // non-blocking. No-op when unchanged.
  SerialStatus set_wake_threshold(std::uint8_t bytes) noexcept;

  // Non-blocking: up to out.size() bytes (capped at kReadChunk).
  ReadResult read(std::span<std::uint8_t> out) noexcept;
  // All of `bytes` or nothing (kWouldBlock / kTooLong).
  SerialStatus write(std::span<const std::uint8_t> bytes) noexcept;
  // Waits up to timeout_ms for input (or a hang-up). kOk when read() has
  // something to report, kNoData on time-out. For simple programs' main
  // loops (nbvscout-sick-stream), never for the state machines, and not for
  // a real-time loop (poll on a tty may wait for a kernel worker, above).
  SerialStatus wait_readable(int timeout_ms) noexcept;

  [[nodiscard]] bool is_open() const noexcept { return fd_ >= 0; }
  [[nodiscard]] std::uint32_t baud() const noexcept { return baud_; }
  [[nodiscard]] int fd() const noexcept { return fd_; }

  // Clock used for read stamps (CLOCK_MONOTONIC, nanoseconds).
  [[nodiscard]] static std::int64_t now_ns() noexcept;

 private:
  SerialStatus fail(SerialStatus s) noexcept;

  std::unique_ptr<LibSerial::SerialPort> port_;
  std::vector<std::uint8_t> write_buffer_;
  std::string path_;
  int fd_ = -1;
  std::uint32_t baud_ = 0;
  std::uint8_t vmin_ = 1;
};

}  // namespace nbvscout::hal::serial
