// read_private_file: reads a small secret file (the link's key) that only
// its owner may read. The file is opened once and checked with fstat on
// that descriptor, so the mode checked is the mode of the bytes read: it
// must be a regular file with none of the mode bits 077 (group or others),
// as ssh demands of private keys. It reads until end of file or until the
// caller's buffer is full (a full buffer: the caller decides whether the
// file was too long), retrying EINTR. The caller owns and wipes the buffer.
//
// Memory: none beyond the caller's buffer. O(buffer size).
#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <span>
#include <string>

namespace nbvscout::hal::fs {

enum class [[nodiscard]] PrivateFileError : std::uint8_t { kOk, kCannotOpen, kNotRegularFile, kTooPermissive, kReadError };

// Reads at most buffer.size() bytes into `buffer`, their count in `length`.
// On failure `message` names the file as "<what> <path>" and the fix.
PrivateFileError read_private_file(const std::filesystem::path& path, const std::string& what, std::span<char> buffer,
                                   std::size_t& length, std::string& message);

}  // namespace nbvscout::hal::fs
