#include "hal/fs/read_private_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <array>
#include <cerrno>
#include <cstdio>
#include <cstring>

namespace nbvscout::hal::fs {

namespace {

class Descriptor {
 public:
  explicit Descriptor(int fd) noexcept : fd_(fd) {}
  Descriptor(const Descriptor&) = delete;
  Descriptor& operator=(const Descriptor&) = delete;
  ~Descriptor() {
    if (fd_ >= 0) ::close(fd_);
  }
  [[nodiscard]] int get() const noexcept { return fd_; }

 private:
  int fd_;
};

std::string octal(unsigned mode) {
  std::array<char, 8> text{};
  std::snprintf(text.data(), text.size(), "%04o", mode & 07777U);
  return text.data();
}

}  // namespace

PrivateFileError read_private_file(const std::filesystem::path& path, const std::string& what, std::span<char> buffer,
                                   std::size_t& length, std::string& message) {
  length = 0;
  const Descriptor fd(::open(path.c_str(), O_RDONLY | O_CLOEXEC | O_NOCTTY));
  if (fd.get() < 0) {
    message = what + " " + path.string() + ": " + std::strerror(errno);
    return PrivateFileError::kCannotOpen;
  }
  struct stat st {};
  if (::fstat(fd.get(), &st) != 0 || !S_ISREG(st.st_mode)) {
    message = what + " " + path.string() + " is not a regular file";
    return PrivateFileError::kNotRegularFile;
  }
  if ((st.st_mode & (S_IRWXG | S_IRWXO)) != 0) {
    message = what + " " + path.string() + " has mode " + octal(st.st_mode) +
              ": it must not be accessible by group or others (chmod 600 " + path.string() + ")";
    return PrivateFileError::kTooPermissive;
  }
  while (length < buffer.size()) {
    const ssize_t n = ::read(fd.get(), buffer.data() + length, buffer.size() - length);
    if (n == 0) break;
    if (n < 0) {
      if (errno == EINTR) continue;
      message = what + " " + path.string() + ": " + std::strerror(errno);
      return PrivateFileError::kReadError;
    }
    length += static_cast<std::size_t>(n);
  }
  return PrivateFileError::kOk;
}

}  // namespace nbvscout::hal::fs
