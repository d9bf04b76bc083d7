// libFuzzer entry point for tests/fuzz/targets/frame_decoder_target.hpp: a failed
// property aborts, so libFuzzer keeps the input as a crash artifact.
#include <cstdint>
#include <cstdio>
#include <cstdlib>

#include "tests/fuzz/targets/frame_decoder_target.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const int failed = nbvscout::fuzz::frame_decoder_one_input(std::span<const std::uint8_t>(data, size));
  if (failed != 0) {
    std::fprintf(stderr, "frame_decoder: property %d failed\n", failed);
    std::abort();
  }
  return 0;
}
