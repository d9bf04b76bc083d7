// libFuzzer entry point for tests/fuzz/targets/telegram_framer_target.hpp: a failed
// property aborts, so libFuzzer keeps the input as a crash artifact.
#include <cstdint>
#include <cstdio>
#include <cstdlib>

#include "tests/fuzz/targets/telegram_framer_target.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const int failed = nbvscout::fuzz::telegram_framer_one_input(std::span<const std::uint8_t>(data, size));
  if (failed != 0) {
    std::fprintf(stderr, "telegram_framer: property %d failed\n", failed);
    std::abort();
  }
  return 0;
}
