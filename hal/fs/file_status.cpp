#include "hal/fs/file_status.hpp"

#include <cstring>

namespace nbvscout::hal::fs {

std::string describe(FileStatus s, std::string_view path, int error_number) {
  std::string out(describe(s));
  out += ' ';
  out += path;
  if (s != FileStatus::kOk && error_number != 0) {
    out += ": ";
    out += std::strerror(error_number);
  }
  return out;
}

}  // namespace nbvscout::hal::fs
