// PtyDevice: the device end of a pseudo-terminal, for emulators that play a
// serial sensor to a real driver.
//
// open() calls openpty(3): the slave (the "sensor's port", e.g. /dev/pts/7)
// is what the driver opens with SerialPort; this class keeps the master and
// also holds the slave open, raw, so that the master never sees a hang-up
// between driver sessions and nothing is echoed back. An optional link path
// is pointed at the slave with an atomic symlink-and-rename, so a driver
// configured with a fixed path finds the device again after unplug(), which
// closes both ends (the driver's descriptor hangs up) and opens a new pair.
// The link path (and its temporary name, link + ".tmp") is only ever
// replaced when nothing is there or it is a symbolic link whose target is
// a pty slave, /dev/pts/N (what this class, or an earlier run killed before
// it could clean up, leaves); anything else (a regular file, a directory, a
// symlink elsewhere) is the user's and is refused. At close the link is
// removed only if it still points at this pair's slave.
// slave_baud() reads the baud rate the driver last set on the slave (the
// master's TCGETS reports the slave's termios on Linux), which lets an
// emulator garble bytes when the two ends disagree, as a real wire would.
//
// Memory: the slave path and link strings (allocated by open()). read() and
// write() are non-blocking and O(bytes); nothing here is for the robot loop.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <string>

namespace nbvscout::hal::serial {

class PtyDevice {
 public:
  PtyDevice() = default;
  ~PtyDevice();
  PtyDevice(const PtyDevice&) = delete;
  PtyDevice& operator=(const PtyDevice&) = delete;

  // Opens a pair; if link_path is not empty, points it at the slave.
  // Returns false with `error` set on failure (a refused link path too).
  [[nodiscard]] bool open(const std::string& link_path, std::string& error);
  // True if open() may put its link at `link_path` (see above); otherwise
  // false with `error` saying what is there. For checking options early.
  [[nodiscard]] static bool link_path_usable(const std::string& link_path, std::string& error);
  void close() noexcept;
  // Closes the pair and opens a new one (new slave path, same link).
  [[nodiscard]] bool unplug_and_replug(std::string& error);
  // Only the close half of unplug (the device stays away until open()).
  void unplug() noexcept;

  // Non-blocking. Return bytes moved, 0 if none, -1 on error.
  [[nodiscard]] long read(std::span<std::uint8_t> out) noexcept;
  [[nodiscard]] long write(std::span<const std::uint8_t> bytes) noexcept;
  // Waits up to timeout_ns for input from the driver. True if readable.
  [[nodiscard]] bool wait_readable(std::int64_t timeout_ns) noexcept;

  // Baud rate the driver's side is set to (0 if unknown).
  [[nodiscard]] std::uint32_t slave_baud() const noexcept;
  [[nodiscard]] const std::string& slave_path() const noexcept { return slave_path_; }
  [[nodiscard]] const std::string& link_path() const noexcept { return link_path_; }
  [[nodiscard]] bool is_open() const noexcept { return master_ >= 0; }
  [[nodiscard]] int master_fd() const noexcept { return master_; }

 private:
  int master_ = -1;
  int slave_ = -1;
  std::string slave_path_;
  std::string link_path_;
};

}  // namespace nbvscout::hal::serial
