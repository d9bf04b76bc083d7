// Reading a map's files whole, without exceptions: the path must name a
// regular file (a directory or a device is an error, not the std::ios
// failure a stream would throw on its first read) of at most `max_bytes`,
// checked before the buffer is allocated. Every map reader (PGM/PNG
// bitmaps, map_server YAML, HouseExpo JSON) goes through it.
//
// Tool-side: allocates the file's size once; O(bytes).
#pragma once

#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>

namespace nbvscout::world {

// Larger than any map file this reads: a 16-bit PGM of kMaxGridCells pixels
// is 128 MiB, the same as text 8 bytes a pixel.
inline constexpr std::size_t kMaxMapFileBytes = std::size_t{512} << 20;

// The file's bytes, or nullopt with `error` naming the file and the reason.
// `what` says what the file is for ("image", "map") in the messages.
[[nodiscard]] std::optional<std::string> read_map_file(const std::filesystem::path& path, const char* what,
                                                       std::string& error, std::size_t max_bytes = kMaxMapFileBytes);

}  // namespace nbvscout::world
