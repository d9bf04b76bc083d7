#include "hal/fs/append_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <utility>

namespace nbvscout::hal::fs {

AppendFile::~AppendFile() { close(); }

AppendFile::AppendFile(AppendFile&& other) noexcept
    : fd_(std::exchange(other.fd_, -1)), error_(other.error_), path_(std::move(other.path_)) {}

AppendFile& AppendFile::operator=(AppendFile&& other) noexcept {
  if (this != &other) {
    close();
    fd_ = std::exchange(other.fd_, -1);
    error_ = other.error_;
    path_ = std::move(other.path_);
  }
  return *this;
}

FileStatus AppendFile::fail(FileStatus s) noexcept {
  error_ = errno;
  return s;
}

FileStatus AppendFile::open(const std::filesystem::path& path) {
  close();
  path_ = path;
  error_ = 0;
  fd_ = ::open(path.c_str(), O_WRONLY | O_CREAT | O_APPEND | O_CLOEXEC, 0600);
  if (fd_ < 0) return fail(FileStatus::kOpenFailed);
  const std::filesystem::path dir = path.has_parent_path() ? path.parent_path() : std::filesystem::path(".");
  const int dfd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (dfd < 0) {
    const FileStatus s = fail(FileStatus::kOpenFailed);
    close();
    return s;
  }
  const int rc = ::fsync(dfd);
  const int sync_errno = errno;
  ::close(dfd);
  if (rc != 0) {
    error_ = sync_errno;
    close();
    return FileStatus::kSyncFailed;
  }
  return FileStatus::kOk;
}

void AppendFile::close() noexcept {
  if (fd_ >= 0) ::close(fd_);
  fd_ = -1;
}

FileStatus AppendFile::append(std::span<const std::uint8_t> bytes) noexcept {
  if (fd_ < 0) return FileStatus::kNotOpen;
  std::size_t done = 0;
  while (done < bytes.size()) {
    const ssize_t n = ::write(fd_, bytes.data() + done, bytes.size() - done);
    if (n < 0) {
      if (errno == EINTR) continue;
      return fail(FileStatus::kWriteFailed);
    }
    done += static_cast<std::size_t>(n);
  }
  while (::fdatasync(fd_) != 0) {
    if (errno != EINTR) return fail(FileStatus::kSyncFailed);
  }
  return FileStatus::kOk;
}

FileStatus AppendFile::truncate(std::uint64_t size) noexcept {
  if (fd_ < 0) return FileStatus::kNotOpen;
  while (::ftruncate(fd_, static_cast<off_t>(size)) != 0) {
    if (errno != EINTR) return fail(FileStatus::kTruncateFailed);
  }
  while (::fdatasync(fd_) != 0) {
    if (errno != EINTR) return fail(FileStatus::kSyncFailed);
  }
  return FileStatus::kOk;
}

FileStatus AppendFile::size(std::uint64_t& bytes) noexcept {
  if (fd_ < 0) return FileStatus::kNotOpen;
  struct stat st {};
  if (::fstat(fd_, &st) != 0) return fail(FileStatus::kReadFailed);
  bytes = static_cast<std::uint64_t>(st.st_size);
  return FileStatus::kOk;
}

std::string AppendFile::message(FileStatus status) const { return describe(status, path_.string(), error_); }

}  // namespace nbvscout::hal::fs
