// The driver's LmsSession against the emulator's LmsDevice with no
// descriptor in between: each side is tested against the documented
// protocol on its own; here they must also agree. A rate mismatch garbles
// bytes as a wire would.
#include <gtest/gtest.h>

#include <cstdint>
#include <vector>

#include "onboard/sick/lms_session.hpp"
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

}  // namespace
}  // namespace nbvscout
