#include "hal/fs/read_whole_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>

namespace nbvscout::hal::fs {

FileStatus read_whole_file(const std::filesystem::path& path, std::vector<std::uint8_t>& out, int& error_number) {
  out.clear();
  error_number = 0;
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) {
    error_number = errno;
    return FileStatus::kOpenFailed;
  }
  struct stat st {};
  if (::fstat(fd, &st) != 0) {
    error_number = errno;
    ::close(fd);
    return FileStatus::kReadFailed;
  }
  out.resize(static_cast<std::size_t>(st.st_size) + 1);  // +1: a file that grew is read on
  std::size_t done = 0;
  for (;;) {
    if (done == out.size()) out.resize(out.size() * 2);
    const ssize_t n = ::read(fd, out.data() + done, out.size() - done);
    if (n < 0) {
      if (errno == EINTR) continue;
      error_number = errno;
      ::close(fd);
      out.clear();
      return FileStatus::kReadFailed;
    }
    if (n == 0) break;
    done += static_cast<std::size_t>(n);
  }
  ::close(fd);
  out.resize(done);
  return FileStatus::kOk;
}

}  // namespace nbvscout::hal::fs
