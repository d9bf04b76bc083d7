// AppendFile: a file that only grows, for write-ahead journals. Each
// append() writes all its bytes with write(2) (retrying EINTR and short
// writes) to a descriptor opened O_WRONLY | O_CREAT | O_APPEND | O_CLOEXEC,
// mode 0600, and then calls fdatasync(2), so when it returns kOk the bytes
// and the file's new size are on the disk and survive a crash or power cut.
// open() also fsync(2)s the parent directory, so a newly created file's
// name is durable too. truncate() cuts a torn tail before appending resumes.
//
// Blocking calls: this is offboard code (the NBV process), never the
// onboard loop. Failures keep errno (last_error()) for the message.
//
// Memory: the descriptor and the path. append() is O(bytes) plus one
// fdatasync; open() is three system calls and one fsync; truncate() is
// ftruncate + fdatasync.
#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <span>
#include <string>

#include "hal/fs/file_status.hpp"

namespace nbvscout::hal::fs {

class AppendFile {
 public:
  AppendFile() noexcept = default;
  ~AppendFile();
  AppendFile(const AppendFile&) = delete;
  AppendFile& operator=(const AppendFile&) = delete;
  AppendFile(AppendFile&& other) noexcept;
  AppendFile& operator=(AppendFile&& other) noexcept;

  // Opens (creating if absent) the file for appending; closes any file open before.
  FileStatus open(const std::filesystem::path& path);
  void close() noexcept;
  // Writes every byte at the end of the file, then fdatasync. On kWriteFailed
  // part of the bytes may have been written (the caller truncates them).
  FileStatus append(std::span<const std::uint8_t> bytes) noexcept;
  // Cuts the file to size bytes and makes that durable.
  FileStatus truncate(std::uint64_t size) noexcept;
  // The file's current size (fstat).
  FileStatus size(std::uint64_t& bytes) noexcept;

  [[nodiscard]] bool is_open() const noexcept { return fd_ >= 0; }
  [[nodiscard]] int last_error() const noexcept { return error_; }
  [[nodiscard]] const std::filesystem::path& path() const noexcept { return path_; }
  // describe(status, path, last_error()).
  [[nodiscard]] std::string message(FileStatus status) const;

 private:
  FileStatus fail(FileStatus s) noexcept;

  int fd_ = -1;
  int error_ = 0;
  std::filesystem::path path_;
};

}  // namespace nbvscout::hal::fs
