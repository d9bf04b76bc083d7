#include "offboard_link/driver/key_file.hpp"

#include <sodium.h>

#include <array>

#include "hal/fs/read_private_file.hpp"

namespace nbvscout::link {

KeyFileError load_key_file(const std::filesystem::path& path, LinkKey& key, std::string& message) {
  std::array<char, 256> buffer{};
  std::size_t length = 0;
  const hal::fs::PrivateFileError read = hal::fs::read_private_file(path, "link key file", buffer, length, message);
  switch (read) {
    case hal::fs::PrivateFileError::kOk:
      break;
    case hal::fs::PrivateFileError::kCannotOpen:
      return KeyFileError::kCannotOpen;
    case hal::fs::PrivateFileError::kNotRegularFile:
      return KeyFileError::kNotRegularFile;
    case hal::fs::PrivateFileError::kTooPermissive:
      return KeyFileError::kTooPermissive;
    case hal::fs::PrivateFileError::kReadError:
      sodium_memzero(buffer.data(), buffer.size());
      return KeyFileError::kReadError;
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

}  // namespace nbvscout::link
