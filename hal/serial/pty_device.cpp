#include "hal/serial/pty_device.hpp"

#include <fcntl.h>
#include <poll.h>
#include <pty.h>
#include <sys/stat.h>
#include <termios.h>
#include <unistd.h>

#include <array>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <string_view>

namespace nbvscout::hal::serial {

namespace {

std::uint32_t speed_to_baud(speed_t s) noexcept {
  switch (s) {
    case B9600:
      return 9600;
    case B19200:
      return 19200;
    case B38400:
      return 38400;
    case B57600:
      return 57600;
    case B115200:
      return 115200;
    case B500000:
      return 500000;
    default:
      return 0;
  }
}

// The target of the symbolic link at `path`, or empty if it is none.
std::string link_target(const std::string& path) {
  std::array<char, 4096> target{};
  const ssize_t n = ::readlink(path.c_str(), target.data(), target.size() - 1);
  return n > 0 ? std::string(target.data(), static_cast<std::size_t>(n)) : std::string();
}

// A pty slave's path: "/dev/pts/" and digits.
bool is_pty_slave_path(const std::string& target) {
  constexpr std::string_view kPts = "/dev/pts/";
  if (target.size() <= kPts.size() || target.compare(0, kPts.size(), kPts) != 0) return false;
  for (std::size_t i = kPts.size(); i < target.size(); ++i) {
    if (target[i] < '0' || target[i] > '9') return false;
  }
  return true;
}

// True if nothing is at `path` or it is a symlink to a pty slave.
bool replaceable(const std::string& path, std::string& error) {
  struct stat st {};
  if (::lstat(path.c_str(), &st) != 0) {
    if (errno == ENOENT) return true;
    error = "cannot use " + path + ": " + std::strerror(errno);
    return false;
  }
  std::string what;
  if (S_ISLNK(st.st_mode)) {
    const std::string target = link_target(path);
    if (is_pty_slave_path(target)) return true;
    what = "a symlink to " + target + ", not to a pty";
  } else if (S_ISREG(st.st_mode)) {
    what = "a regular file";
  } else if (S_ISDIR(st.st_mode)) {
    what = "a directory";
  } else {
    what = "not a symlink";
  }
  error = "refusing to replace " + path + ": it is " + what +
          " (only a missing path or a symlink to a /dev/pts/N pty, as an earlier run leaves, is replaced)";
  return false;
}

}  // namespace

PtyDevice::~PtyDevice() {
  close();
  if (!link_path_.empty() && !slave_path_.empty() && link_target(link_path_) == slave_path_) {
    ::unlink(link_path_.c_str());
  }
}

bool PtyDevice::link_path_usable(const std::string& link_path, std::string& error) {
  return link_path.empty() || (replaceable(link_path, error) && replaceable(link_path + ".tmp", error));
}

bool PtyDevice::open(const std::string& link_path, std::string& error) {
  close();
  if (!link_path_usable(link_path, error)) return false;
  termios raw{};
  ::cfmakeraw(&raw);
  ::cfsetspeed(&raw, B9600);
  std::array<char, 128> name{};
  if (::openpty(&master_, &slave_, name.data(), &raw, nullptr) != 0) {
    error = std::string("openpty: ") + std::strerror(errno);
    master_ = slave_ = -1;
    return false;
  }
  ::fcntl(master_, F_SETFL, ::fcntl(master_, F_GETFL) | O_NONBLOCK);
  ::fcntl(master_, F_SETFD, FD_CLOEXEC);
  ::fcntl(slave_, F_SETFD, FD_CLOEXEC);
  slave_path_ = name.data();
  link_path_ = link_path;
  if (!link_path_.empty()) {
    const std::string tmp = link_path_ + ".tmp";
    ::unlink(tmp.c_str());
    if (::symlink(slave_path_.c_str(), tmp.c_str()) != 0 || ::rename(tmp.c_str(), link_path_.c_str()) != 0) {
      error = "cannot link " + link_path_ + " to " + slave_path_ + ": " + std::strerror(errno);
      close();
      return false;
    }
  }
  return true;
}

void PtyDevice::close() noexcept {
  if (master_ >= 0) ::close(master_);
  if (slave_ >= 0) ::close(slave_);
  master_ = slave_ = -1;
}

void PtyDevice::unplug() noexcept { close(); }

bool PtyDevice::unplug_and_replug(std::string& error) {
  const std::string link = link_path_;
  close();
  return open(link, error);
}

long PtyDevice::read(std::span<std::uint8_t> out) noexcept {
  if (master_ < 0) return -1;
  const ssize_t n = ::read(master_, out.data(), out.size());
  if (n < 0) return (errno == EAGAIN || errno == EINTR) ? 0 : -1;
  return static_cast<long>(n);
}

long PtyDevice::write(std::span<const std::uint8_t> bytes) noexcept {
  if (master_ < 0) return -1;
  const ssize_t n = ::write(master_, bytes.data(), bytes.size());
  if (n < 0) return (errno == EAGAIN || errno == EINTR) ? 0 : -1;
  return static_cast<long>(n);
}

bool PtyDevice::wait_readable(std::int64_t timeout_ns) noexcept {
  if (master_ < 0) return false;
  pollfd p{master_, POLLIN, 0};
  const timespec ts{static_cast<time_t>(timeout_ns / 1'000'000'000), static_cast<long>(timeout_ns % 1'000'000'000)};
  return ::ppoll(&p, 1, timeout_ns > 0 ? &ts : nullptr, nullptr) > 0 && (p.revents & POLLIN) != 0;
}

std::uint32_t PtyDevice::slave_baud() const noexcept {
  if (slave_ < 0) return 0;
  termios t{};
  if (::tcgetattr(slave_, &t) != 0) return 0;
  return speed_to_baud(::cfgetospeed(&t));
}

}  // namespace nbvscout::hal::serial
