#include "hal/net/key_file.hpp"

#include <fcntl.h>
#include <sodium.h>
#include <sys/stat.h>
#include <unistd.h>

#include <array>
#include <cerrno>
#include <cstdio>
#include <cstring>

namespace nbvscout::net {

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

KeyFileError load_key_file(const std::filesystem::path& path, link::LinkKey& key, std::string& message) {
  const Descriptor fd(::open(path.c_str(), O_RDONLY | O_CLOEXEC | O_NOCTTY));
  if (fd.get() < 0) {
    message = "link key file " + path.string() + ": " + std::strerror(errno);
    return KeyFileError::kCannotOpen;
  }
  struct stat st {};
  if (::fstat(fd.get(), &st) != 0 || !S_ISREG(st.st_mode)) {
    message = "link key file " + path.string() + " is not a regular file";
    return KeyFileError::kNotRegularFile;
  }
  if ((st.st_mode & (S_IRWXG | S_IRWXO)) != 0) {
    message = "link key file " + path.string() + " has mode " + octal(st.st_mode) +
              ": it must not be accessible by group or others (chmod 600 " + path.string() + ")";
    return KeyFileError::kTooPermissive;
  }
  std::array<char, 256> buffer{};
  std::size_t length = 0;
  while (length < buffer.size()) {
    const ssize_t n = ::read(fd.get(), buffer.data() + length, buffer.size() - length);
    if (n == 0) break;
    if (n < 0) {
      if (errno == EINTR) continue;
      message = "link key file " + path.string() + ": " + std::strerror(errno);
      sodium_memzero(buffer.data(), buffer.size());
      return KeyFileError::kReadError;
    }
    length += static_cast<std::size_t>(n);
  }
  const bool ok = length < buffer.size() && key.parse_hex(std::string_view(buffer.data(), length));
  sodium_memzero(buffer.data(), buffer.size());
  if (!ok) {
    message = "link key file " + path.string() + " must hold exactly 64 hex digits (32 bytes)";
    return KeyFileError::kBadFormat;
  }
  if (sodium_is_zero(key.bytes().data(), key.bytes().size()) != 0) {
    message = "link key file " + path.string() +
              " holds an all zero key, which anyone can guess: make a random one with "
              "(umask 077; head -c 32 /dev/urandom | od -An -tx1 | tr -d ' \\n' > " +
              path.string() + ")";
    return KeyFileError::kAllZero;
  }
  return KeyFileError::kOk;
}

}  // namespace nbvscout::net
