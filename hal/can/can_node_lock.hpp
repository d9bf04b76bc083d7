// CanNodeLock: one controller per CAN interface and node set. A second
// program that drove the same drives on the same bus would fight the first
// over their CiA 402 state machines and targets, so each program that
// commands nodes takes the lock file
//   <lock dir>/nbvscout-can-<interface>-<node>-<node>...lock
// (node ids ascending, '/' in the interface name as '_'), for SocketCAN and
// the virtual bus alike, with flock(LOCK_EX | LOCK_NB) and its PID written
// in it ("%10d\n"). flock is released by the kernel when the process ends,
// however it ends, so a lock is never stale. A program that finds it taken
// reads the holder's PID from the file (kHeld). release() (and the
// destructor) removes the file while still holding the lock; acquire()
// therefore checks, once it has the lock, that the name still refers to the
// file it locked, and otherwise starts again on the new file.
//
// Start-up only: allocates the path. O(nodes) to build the name, O(1)
// system calls.
#pragma once

#include <sys/types.h>

#include <cstdint>
#include <filesystem>
#include <span>
#include <string>
#include <string_view>

namespace nbvscout::hal::can {

class CanNodeLock {
 public:
  enum class [[nodiscard]] Status : std::uint8_t {
    kOk,
    kHeld,   // holder_pid() has it (0 if it had not written it yet)
    kError,  // the lock directory refused (last_error())
  };

  CanNodeLock() = default;
  ~CanNodeLock() { release(); }
  CanNodeLock(const CanNodeLock&) = delete;
  CanNodeLock& operator=(const CanNodeLock&) = delete;

  [[nodiscard]] static std::string lock_name(std::string_view interface, std::span<const std::uint8_t> nodes);

  Status acquire(const std::filesystem::path& lock_dir, std::string_view interface,
                 std::span<const std::uint8_t> nodes);
  void release() noexcept;

  [[nodiscard]] bool held() const noexcept { return fd_ >= 0; }
  [[nodiscard]] const std::filesystem::path& path() const noexcept { return path_; }
  [[nodiscard]] pid_t holder_pid() const noexcept { return holder_; }
  [[nodiscard]] int last_error() const noexcept { return error_; }

 private:
  std::filesystem::path path_;
  int fd_ = -1;
  pid_t holder_ = 0;
  int error_ = 0;
};

}  // namespace nbvscout::hal::can
