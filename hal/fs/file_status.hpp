// The outcome of a file call in hal/fs, with the errno that explains a
// failure. Nothing in hal/fs throws; callers turn a status and its errno into
// a message with describe(). O(1), no memory beyond the message string.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>

namespace nbvscout::hal::fs {

enum class [[nodiscard]] FileStatus : std::uint8_t {
  kOk,
  kNotOpen,         // the file is not open (never opened, or open failed)
  kOpenFailed,      // open(2) of the file or of its directory failed
  kWriteFailed,     // write(2) failed (ENOSPC, EIO, ...)
  kSyncFailed,      // fdatasync(2)/fsync(2) failed: the data may not be on disk
  kTruncateFailed,  // ftruncate(2) failed
  kReadFailed,      // read(2) or fstat(2) failed
};

[[nodiscard]] constexpr std::string_view describe(FileStatus s) noexcept {
  switch (s) {
    case FileStatus::kOk:
      return "ok";
    case FileStatus::kNotOpen:
      return "file is not open";
    case FileStatus::kOpenFailed:
      return "cannot open";
    case FileStatus::kWriteFailed:
      return "write failed";
    case FileStatus::kSyncFailed:
      return "fdatasync failed (data may not be on disk)";
    case FileStatus::kTruncateFailed:
      return "truncate failed";
    case FileStatus::kReadFailed:
      return "read failed";
  }
  return "unknown file status";
}

// "<what> <path>: <strerror(error_number)>", e.g. "cannot open /x: No such file or directory".
[[nodiscard]] std::string describe(FileStatus s, std::string_view path, int error_number);

}  // namespace nbvscout::hal::fs
