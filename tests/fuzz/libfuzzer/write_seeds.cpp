// Writes the targets' seed inputs into DIR/frame_decoder and
// DIR/telegram_framer, the read-only starting corpora of scripts/fuzz.
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "tests/fuzz/targets/frame_decoder_target.hpp"
#include "tests/fuzz/targets/telegram_framer_target.hpp"

namespace {
void write(const std::filesystem::path& dir, const std::vector<std::vector<std::uint8_t>>& seeds) {
  std::filesystem::create_directories(dir);
  for (std::size_t i = 0; i < seeds.size(); ++i) {
    std::ofstream out(dir / ("seed-" + std::to_string(i)), std::ios::binary);
    out.write(reinterpret_cast<const char*>(seeds[i].data()), static_cast<std::streamsize>(seeds[i].size()));
  }
}
}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: %s DIR\n", argv[0]);
    return 2;
  }
  write(std::filesystem::path(argv[1]) / "frame_decoder", nbvscout::fuzz::frame_decoder_seeds());
  write(std::filesystem::path(argv[1]) / "telegram_framer", nbvscout::fuzz::telegram_framer_seeds());
  return 0;
}
