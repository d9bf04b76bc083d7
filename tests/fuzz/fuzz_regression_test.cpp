// Replays, under the normal build (and ASan/UBSan), every seed of the two
// fuzz targets and every input kept in tests/fuzz/corpus/<target>/: each
// crash a fuzzer ever found is committed there and must stay fixed.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <vector>

#include "tests/fuzz/targets/frame_decoder_target.hpp"
#include "tests/fuzz/targets/telegram_framer_target.hpp"

namespace nbvscout::fuzz {
namespace {

std::vector<std::filesystem::path> corpus(const char* target) {
  const std::filesystem::path dir = std::filesystem::path(NBVSCOUT_SOURCE_DIR) / "tests/fuzz/corpus" / target;
  std::vector<std::filesystem::path> files;
  if (!std::filesystem::is_directory(dir)) return files;
  for (const auto& e : std::filesystem::directory_iterator(dir)) {
    if (e.is_regular_file() && e.path().extension() != ".md") files.push_back(e.path());
  }
  return files;
}

std::vector<std::uint8_t> read(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

TEST(FuzzRegression, FrameDecoderSeedsAndCorpus) {
  for (const auto& s : frame_decoder_seeds()) EXPECT_EQ(frame_decoder_one_input(s), 0);
  for (const auto& f : corpus("frame_decoder")) EXPECT_EQ(frame_decoder_one_input(read(f)), 0) << f;
}

TEST(FuzzRegression, TelegramFramerSeedsAndCorpus) {
  for (const auto& s : telegram_framer_seeds()) EXPECT_EQ(telegram_framer_one_input(s), 0);
  for (const auto& f : corpus("telegram_framer")) EXPECT_EQ(telegram_framer_one_input(read(f)), 0) << f;
}

// Hand-made inputs for the modes the seeds reach least directly.
TEST(FuzzRegression, HandMadeInputs) {
  // Mode 1, an Ack payload [kAck][id 128][accepted]: decodes and re-encodes to itself.
  EXPECT_EQ(frame_decoder_one_input(std::vector<std::uint8_t>{1, 6, 2, 0x80, 0x01, 0}), 0);
  // Mode 3, one Command record: a path to (1 m, 0) at 1 m/s, which the client must clamp.
  const std::vector<std::uint8_t> fast_path{3, 4, 1, 8, 0x05, 0x01, 0x01, 0xD0, 0x0F, 0x00, 0xE8, 0x07};
  EXPECT_EQ(frame_decoder_one_input(fast_path), 0);
  // The framer: a lone STX and half a header at the end of the stream.
  EXPECT_EQ(telegram_framer_one_input(std::vector<std::uint8_t>{0, 0x02, 0x80, 0x05}), 0);
}

}  // namespace
}  // namespace nbvscout::fuzz
