#include "hal/serial/uucp_lock.hpp"

#include <fcntl.h>
#include <signal.h>
#include <unistd.h>

#include <array>
#include <cerrno>
#include <cstdio>
#include <string_view>

#include "hal/os/pid_text.hpp"

namespace nbvscout::hal::serial {

namespace {

// The PID in the file at `path`: > 0, 0 if there is none, -1 if the file is gone.
pid_t read_pid(const std::filesystem::path& path) noexcept {
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC | O_NOFOLLOW);
  if (fd < 0) return errno == ENOENT ? -1 : 0;
  std::array<char, 64> text{};
  const ssize_t n = ::read(fd, text.data(), text.size());
  ::close(fd);
  if (n <= 0) return 0;
  return os::parse_pid(std::string_view(text.data(), static_cast<std::size_t>(n)));
}

// True while process `pid` runs: kill(pid, 0) succeeds (or fails with
// EPERM: another user's) and /proc does not show it as a zombie, which has
// ended but is not yet reaped by its parent (a supervisor that restarts the
// program after SIGKILL may reap it only later).
bool running(pid_t pid) noexcept {
  if (::kill(pid, 0) != 0 && errno != EPERM) return false;
  std::array<char, 32> path{};
  std::snprintf(path.data(), path.size(), "/proc/%d/stat", static_cast<int>(pid));
  const int fd = ::open(path.data(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) return true;  // no /proc: trust kill()
  std::array<char, 512> stat{};
  const ssize_t n = ::read(fd, stat.data(), stat.size() - 1);
  ::close(fd);
  if (n <= 0) return true;
  // "pid (comm) S ...": the state follows the last ')'.
  const std::string_view text(stat.data(), static_cast<std::size_t>(n));
  const std::size_t close_paren = text.rfind(')');
  if (close_paren == std::string_view::npos || close_paren + 2 >= text.size()) return true;
  const char state = text[close_paren + 2];
  return state != 'Z' && state != 'X';
}

}  // namespace

const char* describe(UucpLock::Status s) noexcept {
  switch (s) {
    case UucpLock::Status::kOk:
      return "locked";
    case UucpLock::Status::kHeld:
      return "locked by another process";
    case UucpLock::Status::kUnreadable:
      return "a lock file without a PID exists";
    case UucpLock::Status::kError:
      return "cannot write the lock file";
  }
  return "unknown";
}

std::string UucpLock::lock_name(std::string_view device) {
  std::string_view rest = device;
  if (rest.starts_with("/dev/")) rest.remove_prefix(5);
  while (rest.starts_with("/")) rest.remove_prefix(1);
  std::string name = "LCK..";
  for (const char c : rest) name += c == '/' ? '_' : c;
  return name;
}

UucpLock::Status UucpLock::acquire(const std::filesystem::path& lock_dir, std::string_view device) {
  release();
  holder_ = stale_ = 0;
  error_ = 0;
  path_ = lock_dir / lock_name(device);
  const pid_t self = ::getpid();
  const std::filesystem::path temp = lock_dir / ("LTMP." + std::to_string(self));
  const int fd = ::open(temp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC | O_NOFOLLOW, 0644);
  if (fd < 0) {
    error_ = errno;
    return Status::kError;
  }
  const auto text = os::format_pid(self);
  const bool written = ::write(fd, text.data(), os::kPidTextBytes) == static_cast<ssize_t>(os::kPidTextBytes);
  if (!written) error_ = errno;
  ::close(fd);
  Status result = Status::kError;
  for (int attempt = 0; written && attempt < 3; ++attempt) {
    if (::link(temp.c_str(), path_.c_str()) == 0) {
      held_ = true;
      result = Status::kOk;
      break;
    }
    if (errno != EEXIST) {
      error_ = errno;
      break;
    }
    const pid_t pid = read_pid(path_);
    if (pid < 0) continue;  // removed meanwhile: try again
    if (pid == 0) {
      result = Status::kUnreadable;
      break;
    }
    // Our own PID in a lock we do not hold: an earlier process's, since
    // this one has not taken it.
    if (pid != self && running(pid)) {
      holder_ = pid;
      result = Status::kHeld;
      break;
    }
    stale_ = pid;
    if (::unlink(path_.c_str()) != 0 && errno != ENOENT) {
      error_ = errno;
      break;
    }
  }
  ::unlink(temp.c_str());
  if (result == Status::kError && error_ == 0) error_ = EEXIST;  // it kept coming back
  return result;
}

void UucpLock::release() noexcept {
  if (!held_) return;
  // Only our own lock: a file that no longer holds our PID is someone else's.
  if (read_pid(path_) == ::getpid()) ::unlink(path_.c_str());
  held_ = false;
}

}  // namespace nbvscout::hal::serial
