// Reading the bitmaps of ROS map_server maps: PNG (through libpng's
// simplified API, any bit depth, palette expanded, 16-bit reduced to 8) and
// Netpbm PGM (P5 binary or P2 text, maxval up to 65535, rescaled to 0..255),
// told apart by their first bytes. Pixels keep their channels (1 grey, 2 grey
// + alpha, 3 RGB, 4 RGBA) because map_server averages them itself.
//
// Sizes are checked before anything is allocated for the pixels: 1..65535 a
// side and at most kMaxGridCells (occupancy_grid.hpp) pixels, and a PGM's
// header against the bytes its file holds.
//
// Tool-side code: it allocates width * height * channels bytes and reads the
// file once, O(pixels). Errors are returned, never thrown.
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace nbvscout::world {

struct Image {
  int width = 0;
  int height = 0;
  int channels = 1;
  std::vector<std::uint8_t> pixels;  // row 0 is the top row, channels interleaved

  [[nodiscard]] std::uint8_t at(int x, int y, int channel) const noexcept {
    return pixels[(static_cast<std::size_t>(y) * static_cast<std::size_t>(width) + static_cast<std::size_t>(x)) *
                      static_cast<std::size_t>(channels) +
                  static_cast<std::size_t>(channel)];
  }
};

// nullopt with `error` set when the file is missing, not a regular file,
// truncated, too large, or neither PNG nor PGM.
[[nodiscard]] std::optional<Image> read_image(const std::filesystem::path& path, std::string& error);

}  // namespace nbvscout::world
