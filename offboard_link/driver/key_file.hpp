// The link's pre-shared key file: 64 hex digits (32 bytes), optional
// trailing whitespace, readable by its owner only.
//
// Both programs read it once at start-up and refuse to start when it is
// missing, not a regular file, malformed, accessible to group or others
// (any of the mode bits 077, as ssh does for private keys): a key others can
// read lets anyone in radio range command the robot; or all zero (a
// placeholder or a file filled from /dev/zero, a key anyone can guess).
// hal/fs/read_private_file opens and checks the file (once, fstat on that
// descriptor, so the mode checked is the mode of the bytes read); this
// parses the key (LinkKey::parse_hex) and refuses the all-zero one.
//
// Memory: a 256-byte read buffer, wiped after use. O(file size <= 256).
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>

#include "offboard_link/link_key.hpp"

namespace nbvscout::link {

enum class [[nodiscard]] KeyFileError : std::uint8_t {
  kOk, kCannotOpen, kNotRegularFile, kTooPermissive, kReadError, kBadFormat, kAllZero,
};

// Loads the key into `key`. On failure `message` names the file and the fix.
KeyFileError load_key_file(const std::filesystem::path& path, LinkKey& key, std::string& message);

}  // namespace nbvscout::link
