#include "hal/can/can_node_lock.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cerrno>
#include <vector>

#include "hal/os/pid_text.hpp"

namespace nbvscout::hal::can {

std::string CanNodeLock::lock_name(std::string_view interface, std::span<const std::uint8_t> nodes) {
  std::vector<std::uint8_t> sorted(nodes.begin(), nodes.end());
  std::sort(sorted.begin(), sorted.end());
  std::string name = "nbvscout-can-";
  for (const char c : interface) name += c == '/' ? '_' : c;
  for (const std::uint8_t n : sorted) {
    name += '-';
    name += std::to_string(n);
  }
  name += ".lock";
  return name;
}

CanNodeLock::Status CanNodeLock::acquire(const std::filesystem::path& lock_dir, std::string_view interface,
                                         std::span<const std::uint8_t> nodes) {
  release();
  holder_ = 0;
  error_ = 0;
  path_ = lock_dir / lock_name(interface, nodes);
  for (int attempt = 0; attempt < 8; ++attempt) {
    const int fd = ::open(path_.c_str(), O_RDWR | O_CREAT | O_CLOEXEC | O_NOFOLLOW, 0644);
    if (fd < 0) {
      error_ = errno;
      return Status::kError;
    }
    if (::flock(fd, LOCK_EX | LOCK_NB) != 0) {
      const int e = errno;
      if (e == EWOULDBLOCK) {
        std::array<char, 64> text{};
        const ssize_t n = ::pread(fd, text.data(), text.size(), 0);
        holder_ = n > 0 ? os::parse_pid(std::string_view(text.data(), static_cast<std::size_t>(n))) : 0;
      }
      ::close(fd);
      error_ = e;
      return e == EWOULDBLOCK ? Status::kHeld : Status::kError;
    }
    // Locked; but the holder before may have removed the name meanwhile.
    struct stat by_fd {};
    struct stat by_name {};
    if (::fstat(fd, &by_fd) != 0 || ::stat(path_.c_str(), &by_name) != 0 || by_fd.st_dev != by_name.st_dev ||
        by_fd.st_ino != by_name.st_ino) {
      ::close(fd);
      continue;
    }
    const auto text = os::format_pid(::getpid());
    if (::ftruncate(fd, 0) != 0 ||
        ::pwrite(fd, text.data(), os::kPidTextBytes, 0) != static_cast<ssize_t>(os::kPidTextBytes)) {
      error_ = errno;
      ::close(fd);
      return Status::kError;
    }
    fd_ = fd;
    return Status::kOk;
  }
  error_ = EAGAIN;
  return Status::kError;
}

void CanNodeLock::release() noexcept {
  if (fd_ < 0) return;
  ::unlink(path_.c_str());  // while still locked: see acquire()
  ::close(fd_);
  fd_ = -1;
}

}  // namespace nbvscout::hal::can
