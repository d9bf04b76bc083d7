// Fuzz target for the LMS 2xx byte-stream framer (onboard/sick/
// telegram_framer.hpp) and the measured-values decoder behind it.
//
// The input is a serial byte stream, fed in chunks whose sizes come from the
// input itself, with flush() (the inter-byte timeout) at chosen points.
// Properties: every telegram delivered re-encodes (encode_telegram) to bytes
// that occur contiguously in the input, with a valid CRC; the counters agree
// with the events seen (telegrams, ACK/NAK, resyncs = the four failures);
// decoding the values never writes past the output span. Returns 0, or the
// number of the property that failed.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

namespace nbvscout::fuzz {

[[nodiscard]] int telegram_framer_one_input(std::span<const std::uint8_t> data);
[[nodiscard]] std::vector<std::vector<std::uint8_t>> telegram_framer_seeds();

}  // namespace nbvscout::fuzz
