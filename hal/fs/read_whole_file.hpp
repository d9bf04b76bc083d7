// read_whole_file: reads a regular file into memory in one pass (open,
// fstat for the size hint, read(2) until end of file, retrying EINTR), for
// replaying a journal at start-up. A missing file is kOpenFailed with
// ENOENT, so callers can tell "absent" from "unreadable".
//
// Memory: the file's size, in the caller's vector. O(bytes).
#pragma once

#include <cstdint>
#include <filesystem>
#include <vector>

#include "hal/fs/file_status.hpp"

namespace nbvscout::hal::fs {

// Replaces out with the file's bytes; on failure error_number holds errno.
FileStatus read_whole_file(const std::filesystem::path& path, std::vector<std::uint8_t>& out, int& error_number);

}  // namespace nbvscout::hal::fs
