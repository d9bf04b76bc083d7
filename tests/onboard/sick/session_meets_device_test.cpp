// The driver's LmsSession against the emulator's LmsDevice with no
// descriptor in between: each side is tested against the documented
// protocol on its own; here they must also agree. A rate mismatch garbles
// bytes as a wire would.
#include <gtest/gtest.h>

#include <cstdint>
#include <span>
#include <vector>

#include "onboard/sick/lms_session.hpp"
#include "onboard/sick/lms_status.hpp"
#include "onboard/sick/measured_values.hpp"
#include "onboard/sick/telegram_framer.hpp"
#include "sim/lms_emulator/lms_device.hpp"

namespace nbvscout {
namespace {

TEST(SessionMeetsDevice, FindsASensorStillStreamingAt38400AndBringsItTo500000InMm) {
  lms_emulator::DeviceOptions o;
  o.initial_baud = 38400;
  o.initially_streaming = true;
  o.resolution_cdeg = 100;
  lms_emulator::LmsDevice device(o);
  sick::SessionConfig config;  // 180 deg at 0.5 deg, 500000
  sick::LmsSession session(config);
  sick::TelegramFramer framer;
  std::uint32_t port_baud = 0;
  std::vector<float> room(361, 3.0F);
  std::uint64_t scans = 0;
  double t = 0.0;
  session.start(t);
  for (int step = 0; step < 20000 && scans < 5; ++step, t += 0.001) {
    sick::Action a;
    while (session.next_action(a)) {
      if (a.kind == sick::Action::Kind::kOpenPort) {
        port_baud = a.baud;
        session.on_port_opened(t);
      } else if (a.kind == sick::Action::Kind::kSetBaud) {
        port_baud = a.baud;
        framer.reset();
      } else {
        std::vector<std::uint8_t> bytes(a.bytes.begin(), a.bytes.end());
        if (port_baud != device.baud()) {
          for (auto& b : bytes) b = static_cast<std::uint8_t>(b * 37U + 11U);  // garbled
        }
        device.receive(bytes, t);
      }
    }
    if (step % 27 == 0) device.on_scan(std::span<const float>(room.data(), device.beams()), t);
    // The wire: deliver every queued segment (timing is not this test's concern).
    while (!device.queue().empty()) {
      lms_emulator::WireSegment seg = std::move(device.queue().front());
      device.queue().pop_front();
      if (seg.baud != port_baud) {
        for (auto& b : seg.bytes) b = static_cast<std::uint8_t>(b ^ 0x5AU);
      }
      framer.feed(seg.bytes, [&](sick::TelegramFramer::Event e, const sick::TelegramView& v) {
        if (session.on_event(e, v, t)) ++scans;
      });
      device.on_wire_idle(t);
    }
    session.tick(t);
  }
  EXPECT_EQ(scans, 5U);
  EXPECT_EQ(session.state(), sick::LinkState::kStreaming);
  EXPECT_EQ(device.baud(), 500000U);
  EXPECT_EQ(port_baud, 500000U);
  EXPECT_TRUE(device.millimetres());
  EXPECT_EQ(device.resolution_cdeg(), 50);
  EXPECT_EQ(device.counters().config_writes, 1U);
  EXPECT_GE(session.counters().timeouts, 2U);  // 9600 and 500000 did not answer
}

// Runs the session against the device until `done` or `steps` ms; every
// scan telegram the session hands out is decoded and given to `on_scan`.
template <typename OnScan, typename Done>
void run(lms_emulator::LmsDevice& device, sick::LmsSession& session, double& t, int steps, OnScan on_scan,
         Done done) {
  sick::TelegramFramer framer;
  std::uint32_t port_baud = session.baud();
  std::vector<float> room(401);
  for (std::size_t i = 0; i < room.size(); ++i) room[i] = 1.0F + 0.001F * static_cast<float>(i);
  std::vector<float> out(401);
  for (int step = 0; step < steps && !done(); ++step, t += 0.001) {
    sick::Action a;
    while (session.next_action(a)) {
      if (a.kind == sick::Action::Kind::kOpenPort) {
        port_baud = a.baud;
        session.on_port_opened(t);
      } else if (a.kind == sick::Action::Kind::kSetBaud) {
        port_baud = a.baud;
        framer.reset();
      } else if (port_baud == device.baud()) {
        device.receive(std::vector<std::uint8_t>(a.bytes.begin(), a.bytes.end()), t);
      }
    }
    if (step % 27 == 0) device.on_scan(std::span<const float>(room.data(), device.beams()), t);
    while (!device.queue().empty()) {
      lms_emulator::WireSegment seg = std::move(device.queue().front());
      device.queue().pop_front();
      if (seg.baud == port_baud) {
        framer.feed(seg.bytes, [&](sick::TelegramFramer::Event e, const sick::TelegramView& v) {
          if (!session.on_event(e, v, t)) return;
          sick::MeasuredValuesHeader h;
          ASSERT_EQ(sick::decode_measured_values(v, h, out), sick::DecodeStatus::kOk);
          on_scan(h, std::span<const float>(out.data(), h.count));
        });
      }
      device.on_wire_idle(t);
    }
    session.tick(t);
  }
}

// Every variant, from power-on in cm, in every output mode the driver uses:
// the status after configuring reports what was set, the units round trip
// to mm, and each mode's telegrams carry the beams it asked for.
TEST(SessionMeetsDevice, EveryVariantAndOutputModeRoundTrips) {
  struct Variant {
    std::uint16_t angle;
    std::uint16_t res;
  };
  for (const Variant v : {Variant{180, 100}, Variant{180, 50}, Variant{100, 100}, Variant{100, 50}, Variant{100, 25}}) {
    SCOPED_TRACE(testing::Message() << v.angle << " deg at " << v.res << "/100 deg");
    lms_emulator::LmsDevice device{lms_emulator::DeviceOptions{}};
    sick::SessionConfig config;
    config.angle_deg = v.angle;
    config.resolution_cdeg = v.res;
    ASSERT_EQ(sick::validate(config), sick::SessionConfigError::kOk);
    sick::LmsSession session(config);
    const std::size_t beams = session.beams();
    double t = 0.0;
    session.start(t);
    run(device, session, t, 20000, [](const sick::MeasuredValuesHeader&, std::span<const float>) {},
        [&] { return session.streaming(); });
    ASSERT_TRUE(session.streaming()) << sick::describe(session.state());
    EXPECT_EQ(session.sensor_status().angle_deg, v.angle);
    EXPECT_EQ(session.sensor_status().resolution_cdeg, v.res);
    EXPECT_EQ(session.sensor_status().units, sick::kConfigUnitsMillimetres);
    EXPECT_EQ(session.sensor_status().device_status, 0);
    EXPECT_EQ(session.sensor_status().baud_word, sick::status_baud_word(9600));  // read before the switch
    EXPECT_EQ(session.error_count(), 0U);
    const std::uint16_t first = 3;
    const auto last = static_cast<std::uint16_t>(beams - 2);
    const sick::OutputMode modes[] = {{0, 0, 0}, {3, 0, 0}, {0, first, last}, {2, first, last}};
    for (const sick::OutputMode m : modes) {
      SCOPED_TRACE(testing::Message() << "mean of " << int{m.mean_of} << ", beams " << m.first_beam << ".."
                                      << m.last_beam);
      session.request_output(m);
      int seen = 0;
      run(device, session, t, 5000,
          [&](const sick::MeasuredValuesHeader& h, std::span<const float> r) {
            if (!(session.output_mode() == m)) return;
            ++seen;
            EXPECT_EQ(h.units, sick::Units::kMillimetres);
            EXPECT_EQ(h.averaged_scans, m.mean_of > 1 ? m.mean_of : 1);
            EXPECT_EQ(h.first_beam, m.first_beam);
            EXPECT_EQ(h.count, m.subrange() ? m.last_beam - m.first_beam + 1U : beams);
            const std::size_t beam0 = m.subrange() ? m.first_beam - 1U : 0U;  // 0-based index of r[0]
            EXPECT_NEAR(r[0], 1.0F + 0.001F * static_cast<float>(beam0), 1e-6F);
            EXPECT_EQ(h.status, sick::kStatusByteOk);
          },
          [&] { return seen >= 3; });
      EXPECT_GE(seen, 3);
    }
    EXPECT_TRUE(session.health().healthy());
    EXPECT_EQ(session.counters().refusals, 0U);
  }
}

// A sensor whose status reports a device error is refused, with its error
// list kept for the log, and never streams.
TEST(SessionMeetsDevice, RefusesASensorThatReportsADeviceError) {
  lms_emulator::DeviceOptions o;
  o.device_error = true;
  lms_emulator::LmsDevice device(o);
  sick::LmsSession session(sick::SessionConfig{});
  double t = 0.0;
  session.start(t);
  run(device, session, t, 3000, [](const sick::MeasuredValuesHeader&, std::span<const float>) {},
      [&] { return session.state() == sick::LinkState::kFault; });
  ASSERT_EQ(session.state(), sick::LinkState::kFault);
  EXPECT_EQ(session.refusal(), sick::Refusal::kDeviceError);
  EXPECT_EQ(session.error_count(), 1U);
  EXPECT_FALSE(device.streaming());
  EXPECT_EQ(device.counters().config_writes, 0U);
}

}  // namespace
}  // namespace nbvscout
