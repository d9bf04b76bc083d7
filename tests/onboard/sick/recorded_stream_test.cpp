// Real SICK scans (CARMEN logs) turned back into the 0xB0 telegrams the LMS
// sent, as a continuous byte stream, then framed and decoded: clean, and with
// bit errors and garbage bursts.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <random>
#include <vector>

#include "onboard/sick/measured_values.hpp"
#include "onboard/sick/telegram.hpp"
#include "onboard/sick/telegram_framer.hpp"
#include "offboard/carmen/carmen_log.hpp"

namespace nbvscout::sick {
namespace {

using Bytes = std::vector<std::uint8_t>;

std::vector<std::vector<std::uint16_t>> recorded_scans_cm(const char* name) {
  const std::filesystem::path path = std::filesystem::path(NBVSCOUT_DATA_DIR) / "carmen" / name;
  std::vector<std::vector<std::uint16_t>> scans;
  std::string error;
  const auto log = carmen::read_log(path, error);
  if (!log) return scans;
  for (const auto& rec : log->scans) {
    std::vector<std::uint16_t> cm;
    for (float r : rec.ranges) {
      const long v = std::lround(static_cast<double>(r) * 100.0);
      cm.push_back(v <= 0 || v >= 0x1FF7 ? std::uint16_t{0x1FFF} : static_cast<std::uint16_t>(v));
    }
    scans.push_back(std::move(cm));
  }
  return scans;
}

Bytes telegram_for(const std::vector<std::uint16_t>& cm) {
  Bytes data;
  const auto count = static_cast<std::uint16_t>(cm.size());  // units 00 = cm
  data.push_back(static_cast<std::uint8_t>(count & 0xFF));
  data.push_back(static_cast<std::uint8_t>(count >> 8));
  for (std::uint16_t v : cm) {
    data.push_back(static_cast<std::uint8_t>(v & 0xFF));
    data.push_back(static_cast<std::uint8_t>(v >> 8));
  }
  data.push_back(0x10);  // status
  Bytes out(kMaxTelegramBytes);
  out.resize(encode_telegram(kLmsToHost, reply::kMeasuredValues, data, out));
  return out;
}

class RecordedStream : public ::testing::TestWithParam<const char*> {};

TEST_P(RecordedStream, CleanStreamDecodesEveryScanExactly) {
  const auto scans = recorded_scans_cm(GetParam());
  if (scans.empty()) GTEST_SKIP() << "no CARMEN log " << GetParam() << " under " << NBVSCOUT_DATA_DIR;
  Bytes stream;
  for (const auto& s : scans) {
    const Bytes t = telegram_for(s);
    stream.insert(stream.end(), t.begin(), t.end());
  }
  TelegramFramer framer;
  std::size_t next = 0;
  std::vector<float> ranges(1024);
  framer.feed(stream, [&](TelegramFramer::Event e, const TelegramView& t) {
    ASSERT_EQ(e, TelegramFramer::Event::kTelegram);
    MeasuredValuesHeader h;
    ASSERT_EQ(decode_measured_values(t, h, ranges), DecodeStatus::kOk);
    ASSERT_LT(next, scans.size());
    ASSERT_EQ(h.count, scans[next].size());
    for (std::size_t i = 0; i < h.count; ++i) {
      if (scans[next][i] == 0x1FFF) {
        EXPECT_TRUE(std::isnan(ranges[i]));
      } else {
        EXPECT_NEAR(ranges[i], scans[next][i] * 0.01F, 1e-4F);
      }
    }
    ++next;
  });
  EXPECT_EQ(next, scans.size());
  EXPECT_EQ(framer.counters().resyncs, 0U);
  EXPECT_EQ(framer.counters().garbage_bytes, 0U);
}

TEST_P(RecordedStream, CorruptedStreamNeverYieldsAWrongScan) {
  const auto scans = recorded_scans_cm(GetParam());
  if (scans.empty()) GTEST_SKIP() << "no CARMEN log " << GetParam() << " under " << NBVSCOUT_DATA_DIR;
  std::mt19937 rng(2024);
  std::bernoulli_distribution bit_error(1e-4);
  std::bernoulli_distribution burst(0.02);
  std::uniform_int_distribution<int> any(0, 255);
  Bytes stream;
  std::vector<bool> intact;
  for (const auto& s : scans) {
    Bytes t = telegram_for(s);
    bool clean = true;
    for (auto& b : t) {
      for (int bit = 0; bit < 8; ++bit) {
        if (bit_error(rng)) {
          b ^= static_cast<std::uint8_t>(1U << bit);
          clean = false;
        }
      }
    }
    if (burst(rng)) {
      for (int g = 0; g < 50; ++g) stream.push_back(static_cast<std::uint8_t>(any(rng)));
    }
    intact.push_back(clean);
    stream.insert(stream.end(), t.begin(), t.end());
  }
  TelegramFramer framer;
  std::size_t next = 0;
  std::size_t delivered = 0;
  std::vector<float> ranges(1024);
  framer.feed(stream, [&](TelegramFramer::Event e, const TelegramView& t) {
    if (e != TelegramFramer::Event::kTelegram) return;  // ACK/NAK bytes inside garbage bursts
    MeasuredValuesHeader h;
    ASSERT_EQ(decode_measured_values(t, h, ranges), DecodeStatus::kOk);
    // Match it to the next intact scan; nothing corrupted may come through.
    while (next < scans.size() && !intact[next]) ++next;
    ASSERT_LT(next, scans.size());
    ASSERT_EQ(h.count, scans[next].size());
    for (std::size_t i = 0; i < h.count; ++i) {
      if (scans[next][i] != 0x1FFF) {
        ASSERT_NEAR(ranges[i], scans[next][i] * 0.01F, 1e-4F);
      }
    }
    ++next;
    ++delivered;
  });
  const auto clean = static_cast<std::size_t>(std::count(intact.begin(), intact.end(), true));
  EXPECT_EQ(delivered, clean);
  std::printf("[ figures  ] %s: %zu telegrams, %zu corrupted, %zu delivered, %llu resyncs\n", GetParam(),
              scans.size(), scans.size() - clean, delivered,
              static_cast<unsigned long long>(framer.counters().resyncs));
}

INSTANTIATE_TEST_SUITE_P(CarmenLogs, RecordedStream,
                         ::testing::Values("intel-corrected.log.gz", "csail-corrected.log.gz"));

}  // namespace
}  // namespace nbvscout::sick
