#include "tests/fuzz/targets/telegram_framer_target.hpp"

#include <algorithm>
#include <array>

#include "onboard/sick/crc16.hpp"
#include "onboard/sick/measured_values.hpp"
#include "onboard/sick/telegram.hpp"
#include "onboard/sick/telegram_framer.hpp"

namespace nbvscout::fuzz {

int telegram_framer_one_input(std::span<const std::uint8_t> data) {
  if (data.empty()) return 0;
  // Byte 0: chunk-size seed; the rest is the stream.
  const std::uint8_t seed = data[0];
  const std::span<const std::uint8_t> stream = data.subspan(1);
  sick::TelegramFramer framer;
  std::uint64_t telegrams = 0;
  std::uint64_t acks = 0;
  std::uint64_t naks = 0;
  int failed = 0;
  std::array<std::uint8_t, sick::kMaxTelegramBytes> reencoded{};
  std::array<float, 1024> ranges{};
  const auto on_event = [&](sick::TelegramFramer::Event e, const sick::TelegramView& t) {
    if (e == sick::TelegramFramer::Event::kAckByte) {
      ++acks;
      return;
    }
    if (e == sick::TelegramFramer::Event::kNakByte) {
      ++naks;
      return;
    }
    ++telegrams;
    const std::size_t n = sick::encode_telegram(t.address, t.command, t.data, reencoded);
    if (n == 0) {
      failed = 1;
      return;
    }
    const std::span<const std::uint8_t> frame(reencoded.data(), n);
    const auto crc = static_cast<std::uint16_t>(frame[n - 2] | (frame[n - 1] << 8U));
    if (sick::lms_crc16(frame.first(n - 2)) != crc) failed = 2;
    if (std::search(stream.begin(), stream.end(), frame.begin(), frame.end()) == stream.end()) failed = 3;
    sick::MeasuredValuesHeader header;
    const std::size_t room = 1 + (static_cast<std::size_t>(seed) * 4U) % ranges.size();
    if (sick::decode_measured_values(t, header, std::span<float>(ranges.data(), room)) == sick::DecodeStatus::kOk &&
        header.count > room) {
      failed = 4;
    }
  };
  std::size_t pos = 0;
  std::size_t k = 0;
  while (pos < stream.size()) {
    const std::size_t chunk = 1 + (static_cast<std::size_t>(seed) * 7U + k * 13U) % 97U;
    const std::size_t n = std::min(chunk, stream.size() - pos);
    framer.feed(stream.subspan(pos, n), on_event);
    pos += n;
    if (((seed >> (k % 8U)) & 1U) != 0 && (k % 5U) == 4U) framer.flush(on_event);
    ++k;
  }
  // End of stream: each flush abandons one partial frame (and rescans its bytes).
  for (std::size_t i = 0; i <= stream.size() && framer.mid_frame(); ++i) framer.flush(on_event);
  if (failed != 0) return failed;
  const sick::TelegramFramer::Counters& c = framer.counters();
  if (c.telegrams != telegrams || c.acks != acks || c.naks != naks) return 5;
  if (c.resyncs != c.bad_address + c.bad_length + c.bad_crc + c.truncated) return 6;
  if (framer.mid_frame()) return 7;
  return 0;
}

std::vector<std::vector<std::uint8_t>> telegram_framer_seeds() {
  std::vector<std::vector<std::uint8_t>> seeds;
  std::array<std::uint8_t, sick::kMaxTelegramBytes> t{};
  // A 181-value 0xB0 reply in cm, behind an ACK and some line noise.
  std::vector<std::uint8_t> values{181, 0};
  for (std::uint16_t i = 0; i < 181; ++i) {
    const auto cm = static_cast<std::uint16_t>(200 + 3 * i);
    values.push_back(static_cast<std::uint8_t>(cm & 0xFFU));
    values.push_back(static_cast<std::uint8_t>(cm >> 8U));
  }
  values.push_back(0x10);
  std::vector<std::uint8_t> s{0x00, 0x55, sick::kAck};
  std::size_t n = sick::encode_telegram(sick::kLmsToHost, sick::reply::kMeasuredValues, values, t);
  s.insert(s.end(), t.begin(), t.begin() + static_cast<std::ptrdiff_t>(n));
  seeds.push_back(s);
  // A 0xB6 mean-values reply, then a request and a NAK.
  std::vector<std::uint8_t> mean{4, 3, 0x40, 10, 0, 11, 0, 12, 0, 0x10};
  s.assign(1, 0x21);
  n = sick::encode_telegram(sick::kLmsToHost, sick::reply::kMeanMeasuredValues, mean, t);
  s.insert(s.end(), t.begin(), t.begin() + static_cast<std::ptrdiff_t>(n));
  const std::array<std::uint8_t, 1> mode{sick::mode::kContinuous};
  n = sick::encode_telegram(sick::kHostToLms, sick::command::kOperatingMode, mode, t);
  s.insert(s.end(), t.begin(), t.begin() + static_cast<std::ptrdiff_t>(n));
  s.push_back(sick::kNak);
  seeds.push_back(s);
  // A telegram with a bad CRC, then a good one starting inside it.
  s.assign(1, 0x03);
  n = sick::encode_telegram(sick::kLmsToHost, sick::reply::kMeasuredValues, values, t);
  std::vector<std::uint8_t> broken(t.begin(), t.begin() + static_cast<std::ptrdiff_t>(n));
  broken[n - 1] ^= 0xFFU;
  s.insert(s.end(), broken.begin(), broken.begin() + 20);
  s.insert(s.end(), t.begin(), t.begin() + static_cast<std::ptrdiff_t>(n));
  seeds.push_back(s);
  return seeds;
}

}  // namespace nbvscout::fuzz
