// UucpLock: the serial device's lock file, the convention Linux serial
// programs share (FHS: /var/lock, which is /run/lock): a file LCK..<name>
// in the lock directory holding the owner's PID as "%10d\n". <name> is the
// configured device path after /dev/, with '/' replaced by '_' (ttyS0 for
// /dev/ttyS0, serial_by-id_usb-X for /dev/serial/by-id/usb-X), or the
// whole path so for a device outside /dev (tmp_lms0 for /tmp/lms0).
//
// acquire() writes the PID to a temporary file in the lock directory and
// link(2)s it to the lock's name, so the lock appears whole or not at all,
// and link() fails if it exists. An existing lock whose PID is alive
// (kill(pid, 0) succeeds or fails with EPERM, and /proc/PID/stat does not
// show a zombie) is held: kHeld with that PID. One whose process is gone
// (ESRCH, or a zombie not yet reaped) is stale, left by a crash or SIGKILL:
// it is removed and the link tried again. So a robot program that was
// killed starts again without help, and a second one refuses. A lock file
// that holds no PID is not ours to remove: kUnreadable. Two programs that
// find the same stale lock at the same instant can both remove it; that
// window is a few system calls, and the CAN node lock (flock, atomic)
// still lets only one of them run.
//
// The lock names the configured path, so it survives the device vanishing
// and being reopened (a cable pull, an emulator restart); another path to
// the same device (a symlink) is covered by TIOCEXCL on the open port
// (serial_port.hpp). release() (and the destructor) removes the file.
//
// Start-up only: allocates the paths. O(1) system calls.
#pragma once

#include <sys/types.h>

#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>

namespace nbvscout::hal::serial {

class UucpLock {
 public:
  enum class [[nodiscard]] Status : std::uint8_t {
    kOk,
    kHeld,        // holder_pid() has it
    kUnreadable,  // a lock file without a PID in it
    kError,       // the lock directory refused (last_error())
  };

  UucpLock() = default;
  ~UucpLock() { release(); }
  UucpLock(const UucpLock&) = delete;
  UucpLock& operator=(const UucpLock&) = delete;

  // LCK..<name> for `device` (see above).
  [[nodiscard]] static std::string lock_name(std::string_view device);

  Status acquire(const std::filesystem::path& lock_dir, std::string_view device);
  void release() noexcept;

  [[nodiscard]] bool held() const noexcept { return held_; }
  [[nodiscard]] const std::filesystem::path& path() const noexcept { return path_; }
  // The PID in the lock file after kHeld.
  [[nodiscard]] pid_t holder_pid() const noexcept { return holder_; }
  // The dead process whose lock acquire() took over (0: none).
  [[nodiscard]] pid_t stale_pid() const noexcept { return stale_; }
  [[nodiscard]] int last_error() const noexcept { return error_; }

 private:
  std::filesystem::path path_;
  pid_t holder_ = 0;
  pid_t stale_ = 0;
  int error_ = 0;
  bool held_ = false;
};

[[nodiscard]] const char* describe(UucpLock::Status s) noexcept;

}  // namespace nbvscout::hal::serial
