// Fuzz target for the radio link's decoding side (frame parser, tag check,
// payload codecs, the robot's link client). One function, used by the
// libFuzzer binary (clang, ASan + UBSan) and by the regression replay test
// (every file under tests/fuzz/corpus/frame_decoder/).
//
// The first input byte picks what the rest is:
//   0  a TCP byte stream for FrameParser (fed in input-chosen chunks), every
//      frame then tag-checked and decoded as its type;
//   1  a type byte and a payload: decoded directly (no tag in the way); when
//      accepted it must re-encode to exactly the same bytes;
//   2  a type byte and a payload, sealed into a frame: it must parse and
//      verify, and no single changed byte may verify;
//   3  records (type, sequence step, length, payload) sealed as the base and
//      fed to a connected LinkClient: whatever arrives, every command it
//      hands out must be inside the limits.
// Returns 0, or the number of the property that failed.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

namespace nbvscout::fuzz {

[[nodiscard]] int frame_decoder_one_input(std::span<const std::uint8_t> data);
// Seed inputs: valid frames and payloads of every type, for each mode.
[[nodiscard]] std::vector<std::vector<std::uint8_t>> frame_decoder_seeds();

}  // namespace nbvscout::fuzz
