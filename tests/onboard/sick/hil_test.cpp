// HIL: nbvscout-lms-emulator and the LMS driver on a real pty at 500000
// baud, with real LibSerial; no mock serial anywhere. Timing assertions
// state only the requirement, with the margins a shared machine needs.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cstdio>
#include <string>

#include "onboard/sick/telegram_framer.hpp"
#include "tests/onboard/sick/hil_link.hpp"

namespace nbvscout::hil {
namespace {

using sick::LinkState;

TEST(SickLinkHil, StartsFrom9600AndStreams2000TelegramsWithoutLoss) {
  Link link;
  std::string error;
  ASSERT_TRUE(link.start({}, 100, error)) << error;  // power-on 9600; 1 deg: 75 scans/s
  const double t0 = Link::now_s();
  ASSERT_TRUE(link.run_until([&] { return link.driver->session().state() == LinkState::kStreaming; }, 10.0))
      << "state " << sick::describe(link.driver->session().state());
  std::printf("[ figures ] start-up 9600 -> streaming at 500000: %.3f s\n", Link::now_s() - t0);
  EXPECT_EQ(link.driver->session().baud(), 500000U);
  EXPECT_EQ(link.driver->session().counters().timeouts, 0U);  // the LMS answered the 9600 probe
  ASSERT_TRUE(link.run_until([&] { return link.sink->scans >= 2000; }, 60.0)) << link.sink->scans << " scans";
  const std::string stats = link.emulator.stop();
  link.run_for(0.1);
  const std::uint64_t sent = json_counter(stats, "scan_telegrams_sent");
  std::printf("[ figures ] emulator %s\n[ figures ] driver received %llu scans\n", stats.c_str(),
              static_cast<unsigned long long>(link.sink->scans));
  EXPECT_EQ(json_counter(stats, "baud_changes"), 1U);
  // Loss is counted against the telegrams the emulator put on the wire (its
  // own scans_not_sent only says the emulator process ran late on a loaded
  // machine and skipped a sensor scan).
  EXPECT_GE(link.sink->scans + 1, sent);  // at most the one in flight when the emulator stopped
  EXPECT_LE(link.sink->scans, sent);
  EXPECT_EQ(link.sink->mismatches, 0U);
  const auto& f = link.driver->framer_counters();
  EXPECT_EQ(f.bad_crc, 0U);
  EXPECT_EQ(f.resyncs, 0U);
  // A NoData episode here only means this process was descheduled for three
  // scan periods on a loaded machine: it is reported, not failed on; a
  // restart of the start-up sequence would lose telegrams and is.
  std::printf("[ figures ] watchdog NoData episodes: %llu\n",
              static_cast<unsigned long long>(link.driver->session().counters().nodata));
  EXPECT_EQ(link.driver->session().counters().restarts, 0U);
  EXPECT_EQ(link.driver->counters().decode_errors, 0U);
}

TEST(SickLinkHil, BitErrorsNeverHandOutACorruptScanAndTheStreamComesBackAtOnce) {
  Link link;
  std::string error;
  ASSERT_TRUE(link.start({"--ber", "1e-4", "--seed", "7"}, 50, error)) << error;
  ASSERT_TRUE(link.run_until([&] { return link.driver->session().state() == LinkState::kStreaming; }, 20.0))
      << "state " << sick::describe(link.driver->session().state());
  ASSERT_TRUE(link.run_until([&] { return link.sink->scans >= 300; }, 40.0)) << link.sink->scans;
  const std::string stats = link.emulator.stop();
  link.run_for(0.1);
  std::printf("[ figures ] emulator %s\n[ figures ] driver received %llu scans, %llu CRC errors, %llu resyncs\n",
              stats.c_str(), static_cast<unsigned long long>(link.sink->scans),
              static_cast<unsigned long long>(link.driver->framer_counters().bad_crc),
              static_cast<unsigned long long>(link.driver->framer_counters().resyncs));
  const std::uint64_t sent = json_counter(stats, "scan_telegrams_sent");
  const std::uint64_t damaged = json_counter(stats, "scan_telegrams_damaged");
  EXPECT_GT(damaged, 0U);
  EXPECT_GT(link.driver->framer_counters().bad_crc, 0U);
  EXPECT_EQ(link.sink->mismatches, 0U);  // no corrupt scan is ever handed out
  // Every telegram that arrived intact was handed out: after each error the
  // stream is back with the very next good telegram (one may be in flight).
  EXPECT_GE(link.sink->scans + 1, sent - damaged);
}

TEST(SickLinkHil, StreamsAgainWithin2SecondsAfterAnUnplug) {
  Link link;
  std::string error;
  ASSERT_TRUE(link.start({"--replug-after", "0.3"}, 50, error)) << error;
  ASSERT_TRUE(link.run_until([&] { return link.sink->scans >= 20; }, 20.0));
  for (int round = 0; round < 2; ++round) {
    const std::uint64_t losses = link.driver->counters().port_losses;
    const double t_unplug = Link::now_s();
    ASSERT_TRUE(link.emulator.unplug());
    ASSERT_TRUE(link.run_until([&] { return link.driver->counters().port_losses > losses; }, 2.0));
    EXPECT_FALSE(link.driver->session().streaming());
    const std::uint64_t before = link.sink->scans;
    ASSERT_TRUE(link.run_until([&] { return link.sink->scans > before; }, 5.0));
    const double back = Link::now_s() - t_unplug;
    std::printf("[ figures ] unplug %d: streaming again %.3f s after the unplug (device away 0.3 s)\n", round,
                back);
    EXPECT_LT(back, 2.0);
    EXPECT_EQ(link.driver->session().state(), LinkState::kStreaming);
  }
  EXPECT_EQ(link.driver->session().counters().reconnects, 2U);
  EXPECT_EQ(link.sink->mismatches, 0U);
}

double measured_rate(Link& link, std::uint16_t rate, double window_s) {
  EXPECT_EQ(link.server->set_rate(rate), sensor_server::ServerStatus::kOk);
  std::uint64_t seen = link.server->counters().served;
  std::int64_t first = 0;
  std::int64_t last = 0;
  std::size_t n = 0;
  const double end = Link::now_s() + window_s;
  while (Link::now_s() < end) {
    link.step();
    if (const auto* s = link.server->latest_after(seen)) {
      seen = s->sequence;
      if (n == 0) first = s->raw.stamp_ns;
      last = s->raw.stamp_ns;
      ++n;
    }
  }
  return n < 2 ? 0.0 : static_cast<double>(n - 1) / (static_cast<double>(last - first) * 1e-9);
}

TEST(SickLinkHil, SpeedModesDeliverTheirRatesWithinTenPercent) {
  Link link;
  std::string error;
  ASSERT_TRUE(link.start({}, 50, error)) << error;
  ASSERT_TRUE(link.run_until([&] { return link.sink->scans >= 10; }, 20.0));
  for (const auto& [rate, window] : {std::pair<std::uint16_t, double>{30, 3.0}, {5, 3.0}, {1, 5.5}}) {
    const double got = measured_rate(link, rate, window);
    std::printf("[ figures ] speed mode %u scans/s: measured %.3f scans/s\n", rate, got);
    EXPECT_NEAR(got, rate, 0.1 * rate);
  }
}

TEST(SickLinkHil, BatchAndSensorAveragingDeliverWhatWasAsked) {
  Link link;
  std::string error;
  ASSERT_TRUE(link.start({}, 50, error)) << error;
  ASSERT_TRUE(link.run_until([&] { return link.sink->scans >= 10; }, 20.0));
  ASSERT_EQ(link.server->request_batch(10), sensor_server::ServerStatus::kOk);
  ASSERT_TRUE(link.run_until([&] { return link.server->batch_ready(); }, 3.0));
  const auto batch = link.server->batch();
  ASSERT_EQ(batch.size(), 10U);
  for (std::size_t i = 1; i < batch.size(); ++i) {
    EXPECT_EQ(batch[i].raw.sequence, batch[i - 1].raw.sequence + 1);  // consecutive scans
    EXPECT_TRUE(batch[i].fitted);
    EXPECT_GT(batch[i].fit.polylines.size(), 0U);
  }

  ASSERT_EQ(link.server->set_mean(5), sensor_server::ServerStatus::kOk);
  std::vector<std::int64_t> stamps;
  std::uint64_t seen = link.server->counters().served;
  ASSERT_TRUE(link.run_until(
      [&] {
        if (const auto* s = link.server->latest_after(seen)) {
          seen = s->sequence;
          EXPECT_EQ(s->raw.header.averaged_scans, 5);
          stamps.push_back(s->raw.stamp_ns);
        }
        return stamps.size() >= 8;
      },
      5.0));
  EXPECT_EQ(link.driver->session().output_mode().mean_of, 5);
  const double period = static_cast<double>(stamps.back() - stamps.front()) * 1e-9 / 7.0;
  std::printf("[ figures ] mean of 5: one 0xB6 every %.1f ms (expected %.1f)\n", period * 1e3, 5 * 2000.0 / 75.0);
  EXPECT_NEAR(period, 5.0 * 2.0 / 75.0, 0.1 * 5.0 * 2.0 / 75.0);
  EXPECT_EQ(link.sink->mismatches, 0U);  // the mean of identical scans is the scan

  ASSERT_EQ(link.server->set_continuous(), sensor_server::ServerStatus::kOk);
  ASSERT_TRUE(link.run_until([&] { return link.driver->session().output_mode().mean_of == 0; }, 2.0));
  seen = link.server->counters().served;
  ASSERT_TRUE(link.run_until([&] { return link.server->latest_after(seen) != nullptr; }, 2.0));
  EXPECT_EQ(link.server->latest_after(seen)->raw.header.averaged_scans, 1);
}

TEST(SickLinkHil, SurvivesDroppedBytesGarbageBurstsAndStalls) {
  Link link;
  std::string error;
  // 0.15 s stalls are longer than 3 scan periods (80 ms): the watchdog must
  // enter NoData and come back without a restart.
  ASSERT_TRUE(link.start({"--drop", "1e-4", "--garbage-per-s", "4", "--garbage-bytes", "64", "--stall-prob", "0.03",
                          "--stall-s", "0.15", "--seed", "11"},
                         50, error))
      << error;
  ASSERT_TRUE(link.run_until([&] { return link.driver->session().streaming(); }, 20.0));
  const std::uint64_t start = link.sink->scans;
  link.run_for(6.0);
  const std::string stats = link.emulator.stop();
  std::printf("[ figures ] emulator %s\n[ figures ] driver: %llu scans, %llu garbage bytes, %llu resyncs, %llu NoData\n",
              stats.c_str(), static_cast<unsigned long long>(link.sink->scans - start),
              static_cast<unsigned long long>(link.driver->framer_counters().garbage_bytes),
              static_cast<unsigned long long>(link.driver->framer_counters().resyncs),
              static_cast<unsigned long long>(link.driver->session().counters().nodata));
  EXPECT_GT(json_counter(stats, "garbage_bursts"), 0U);
  EXPECT_GT(json_counter(stats, "stalls"), 0U);
  EXPECT_GT(link.sink->scans - start, 100U);
  EXPECT_EQ(link.sink->mismatches, 0U);
  EXPECT_GT(link.driver->framer_counters().resyncs, 0U);
  EXPECT_GT(link.driver->session().counters().nodata, 0U);
  EXPECT_EQ(link.driver->session().counters().restarts, 0U);
  const std::uint64_t sent = json_counter(stats, "scan_telegrams_sent");
  const std::uint64_t damaged = json_counter(stats, "scan_telegrams_damaged");
  EXPECT_GE(link.sink->scans + 1, sent - damaged);
}

struct WireRate {
  double bytes_per_s = 0.0;
  double telegram_period_ms = 0.0;
  std::size_t telegrams = 0;
};

// Reads the raw stream of an emulator started "still switched" from an
// earlier run (streaming at `baud`) for `seconds`, between the ends of the
// first and the last complete telegram (read stamps; a late read only shifts
// bytes between windows, so the means are robust on a busy machine).
WireRate measure_wire(const char* baud, double seconds) {
  WireRate w;
  lms_emulator::EmulatorProcess emulator;
  std::string error;
  const std::string link = "/tmp/nbv-lms-pace-" + std::to_string(::getpid());
  EXPECT_TRUE(emulator.start(NBVSCOUT_LMS_EMULATOR, link, {"--room", "6x4", "--baud", baud, "--streaming"}, error))
      << error;
  hal::serial::SerialPort port;
  EXPECT_EQ(port.open(link, static_cast<std::uint32_t>(std::stoul(baud))), hal::serial::SerialStatus::kOk);
  sick::TelegramFramer framer;
  std::array<std::uint8_t, 4096> buf{};
  std::int64_t first_end = 0;
  std::int64_t last_end = 0;
  std::uint64_t bytes_after_first = 0;
  std::uint64_t bytes_at_last = 0;
  const std::int64_t until = hal::serial::SerialPort::now_ns() + static_cast<std::int64_t>(seconds * 1e9);
  while (hal::serial::SerialPort::now_ns() < until) {
    (void)port.wait_readable(5);
    const auto r = port.read(buf);
    if (r.status != hal::serial::SerialStatus::kOk) continue;
    for (std::size_t i = 0; i < r.bytes; ++i) {
      if (first_end != 0) ++bytes_after_first;
      framer.feed(std::span<const std::uint8_t>(&buf[i], 1), [&](sick::TelegramFramer::Event e, const sick::TelegramView& v) {
        if (e != sick::TelegramFramer::Event::kTelegram || v.command != sick::reply::kMeasuredValues) return;
        EXPECT_EQ(v.data.size(), 2U + 2U * 361U + 1U);  // 361 values: 732 bytes with header and CRC
        if (first_end == 0) {
          first_end = r.stamp_ns;
        } else {
          last_end = r.stamp_ns;
          bytes_at_last = bytes_after_first;
          ++w.telegrams;
        }
      });
    }
  }
  (void)emulator.stop();
  if (w.telegrams == 0) return w;
  const double span = static_cast<double>(last_end - first_end) * 1e-9;
  w.bytes_per_s = static_cast<double>(bytes_at_last) / span;
  w.telegram_period_ms = span * 1e3 / static_cast<double>(w.telegrams);
  return w;
}

TEST(SickLinkHil, EmulatorPacesBytesAsTheWireCarriesThem) {
  // At 38400 baud a 732-byte telegram (190.6 ms) is longer than the scan
  // period, so the wire runs full: 3840 bytes/s, one telegram per 190.6 ms.
  const WireRate slow = measure_wire("38400", 2.5);
  std::printf("[ figures ] 38400 baud, wire full: %.0f bytes/s (38400 / 10 = 3840), one telegram every %.1f ms "
              "(732 x 10 / 38400 = 190.6)\n",
              slow.bytes_per_s, slow.telegram_period_ms);
  EXPECT_NEAR(slow.bytes_per_s, 3840.0, 0.05 * 3840.0);
  EXPECT_NEAR(slow.telegram_period_ms, 190.6, 0.05 * 190.6);
  // At 500000 baud the same telegram takes 14.64 ms and the sensor's 0.5 deg
  // scan period (26.7 ms, 37.5 scans/s) sets the pace.
  const WireRate fast = measure_wire("500000", 1.5);
  std::printf("[ figures ] 500000 baud: one telegram every %.2f ms (2 / 75 s = 26.67)\n", fast.telegram_period_ms);
  EXPECT_NEAR(fast.telegram_period_ms, 2000.0 / 75.0, 0.05 * 2000.0 / 75.0);
}

// The status, error, units and subrange round trips on a real pty: the
// driver reads the sensor's status block (what it set must be what the
// sensor reports), its empty error list, the mm units it wrote over the
// power-on cm, and streams a subrange and a mean subrange whose beams the
// CheckingSink compares with the room along the bearings the driver gave.
TEST(SickLinkHil, StatusErrorsUnitsAndSubrangesRoundTrip) {
  Link link;
  std::string error;
  ASSERT_TRUE(link.start({}, 50, error)) << error;  // power-on: 9600, cm
  ASSERT_TRUE(link.run_until([&] { return link.driver->session().streaming(); }, 15.0))
      << "state " << sick::describe(link.driver->session().state());
  const sick::LmsSession& s = link.driver->session();
  ASSERT_TRUE(s.have_sensor_status());
  EXPECT_EQ(s.sensor_status().device_status, 0);
  EXPECT_EQ(s.sensor_status().angle_deg, 180);
  EXPECT_EQ(s.sensor_status().resolution_cdeg, 50);
  EXPECT_EQ(s.sensor_status().units, sick::kConfigUnitsMillimetres);
  EXPECT_EQ(s.error_count(), 0U);
  EXPECT_EQ(s.refusal(), sick::Refusal::kNone);
  ASSERT_TRUE(link.run_until([&] { return link.sink->scans >= 20; }, 10.0));
  EXPECT_EQ(link.sink->last_header.units, sick::Units::kMillimetres);
  EXPECT_TRUE(s.health().healthy());
  struct Case {
    sick::OutputMode mode;
    std::size_t beams;
  };
  for (const Case c : {Case{{0, 91, 271}, 181}, Case{{4, 91, 271}, 181}, Case{{0, 1, 361}, 361}, Case{{}, 361}}) {
    SCOPED_TRACE(testing::Message() << "mean of " << int{c.mode.mean_of} << ", beams " << c.mode.first_beam
                                    << ".." << c.mode.last_beam);
    link.forced_output = c.mode;
    ASSERT_TRUE(link.run_until([&] { return s.output_mode() == c.mode; }, 5.0));
    const std::uint64_t before = link.sink->scans;
    ASSERT_TRUE(link.run_until(
        [&] { return link.sink->scans >= before + 5 && link.sink->last_header.count == c.beams; }, 10.0));
    EXPECT_EQ(link.sink->last_header.first_beam, c.mode.first_beam);
    EXPECT_EQ(link.sink->last_header.averaged_scans, c.mode.mean_of > 1 ? c.mode.mean_of : 1);
  }
  EXPECT_EQ(link.sink->mismatches, 0U);
  EXPECT_EQ(link.driver->counters().decode_errors, 0U);
}

// A sensor whose status block reports a device error is refused with a
// clear message; its 0x32 error list is in the start-up log; nothing streams.
TEST(SickLinkHil, RefusesASensorWhoseStatusReportsAnError) {
  Link link;
  std::string error;
  ASSERT_TRUE(link.start({"--device-error"}, 50, error)) << error;
  ASSERT_TRUE(link.run_until([&] { return link.driver->session().state() == LinkState::kFault; }, 10.0))
      << "state " << sick::describe(link.driver->session().state());
  const sick::LmsSession& s = link.driver->session();
  EXPECT_EQ(s.refusal(), sick::Refusal::kDeviceError);
  const std::string message = sick::describe(s.refusal());
  std::printf("[ figures ] refusal: %s; %zu error(s) logged, first type 0x%02X number 0x%02X\n", message.c_str(),
              s.error_count(), s.errors().empty() ? 0U : s.errors()[0].type,
              s.errors().empty() ? 0U : s.errors()[0].number);
  EXPECT_NE(message.find("device error"), std::string::npos);
  EXPECT_EQ(s.error_count(), 1U);
  link.run_for(0.5);
  EXPECT_EQ(link.sink->scans, 0U);
  EXPECT_EQ(s.counters().refusals, 1U);
}

// A real LMS keeps power and its 500 kbaud when its cable is pulled; a
// driver that starts fresh after the replug must still find it: 9600 goes
// unanswered, 500000 answers.
TEST(SickLinkHil, AFreshDriverFindsASensorLeftAt500000AfterAReplug) {
  Link link;
  std::string error;
  ASSERT_TRUE(link.start({"--replug-after", "0.3"}, 50, error)) << error;
  ASSERT_TRUE(link.run_until([&] { return link.sink->scans >= 10; }, 15.0));
  link.stop_driver();
  ASSERT_TRUE(link.emulator.unplug());
  ::usleep(600000);  // the device is back after 0.3 s, still at 500000
  const std::uint64_t before = link.sink->scans;
  const double t0 = Link::now_s();
  link.fresh_driver(50);
  ASSERT_TRUE(link.run_until([&] { return link.sink->scans > before; }, 10.0))
      << "state " << sick::describe(link.driver->session().state());
  std::printf("[ figures ] fresh driver streaming %.3f s after start (probe 9600, then 500000)\n",
              Link::now_s() - t0);
  EXPECT_EQ(link.driver->session().baud(), 500000U);
  // The 9600 probe went unanswered: it timed out, or a stray 0x15 in the
  // 500 kbaud stream (garbage at 9600) read as its NAK and moved it on.
  const auto& c = link.driver->session().counters();
  EXPECT_GE(c.timeouts + c.naks, 1U);
  EXPECT_EQ(c.reconnects, 0U);
  const std::string stats = link.emulator.stop();
  EXPECT_EQ(json_counter(stats, "baud_changes"), 1U);  // the first driver's switch only
  EXPECT_EQ(json_counter(stats, "config_writes"), 1U);  // units already mm for the second
  EXPECT_EQ(link.sink->mismatches, 0U);
}

// The status byte ending each telegram is the sensor's health: an LMS that
// reports pollution (0x90) still streams, and the driver says it is unhealthy.
TEST(SickLinkHil, TheTrailingStatusByteIsReportedAsHealth) {
  Link link;
  std::string error;
  ASSERT_TRUE(link.start({"--status-byte", "144"}, 100, error)) << error;
  ASSERT_TRUE(link.run_until([&] { return link.sink->scans >= 10; }, 15.0));
  const sick::SensorHealth& h = link.driver->session().health();
  EXPECT_FALSE(h.healthy());
  EXPECT_EQ(h.last_status_byte, 0x90);
  EXPECT_GE(h.unhealthy_telegrams, 10U);
  EXPECT_EQ(link.sink->last_header.status, 0x90);
}

// The 100 deg variant at 0.25 deg: 401 beams from -50 to +50 deg, a full
// scan once per four mirror turns (the LMS interlaces four 1 deg scans
// offset by 0.25 deg), 75/4 = 18.75 scans/s; the status reports the variant.
TEST(SickLinkHil, TheQuarterDegreeVariantStreamsFullInterlacedScansAtAQuarterOfTheMirrorRate) {
  Link link;
  std::string error;
  ASSERT_TRUE(link.start({}, 25, error, 100)) << error;
  ASSERT_TRUE(link.run_until([&] { return link.sink->scans >= 5; }, 15.0))
      << "state " << sick::describe(link.driver->session().state());
  EXPECT_EQ(link.driver->session().sensor_status().angle_deg, 100);
  EXPECT_EQ(link.driver->session().sensor_status().resolution_cdeg, 25);
  EXPECT_EQ(link.sink->last_header.count, 401);
  const std::uint64_t n0 = link.sink->scans;
  const std::int64_t t0 = link.sink->last_stamp_ns;
  ASSERT_TRUE(link.run_until([&] { return link.sink->scans >= n0 + 56; }, 10.0));
  const double rate = static_cast<double>(link.sink->scans - n0) /
                      (static_cast<double>(link.sink->last_stamp_ns - t0) * 1e-9);
  std::printf("[ figures ] 100 deg at 0.25 deg: %.2f scans/s of 401 beams\n", rate);
  EXPECT_NEAR(rate, 75.0 / 4.0, 0.1 * 75.0 / 4.0);
  EXPECT_EQ(link.sink->mismatches, 0U);
}

}  // namespace
}  // namespace nbvscout::hil
