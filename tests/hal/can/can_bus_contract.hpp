// The CanBus contract (hal/can/can_bus.hpp) as a typed GoogleTest suite. Each
// implementation instantiates it with a Factory that has
//   static std::string unavailable();   // empty when the bus can be used here
//   static std::unique_ptr<hal::can::CanBus> open(std::span<const hal::can::CanFilter>);
// and every endpoint a Factory opens in one test is on the same bus.
#pragma once

#include <gtest/gtest.h>
#include <linux/can/error.h>
#include <poll.h>
#include <time.h>

#include <chrono>
#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "hal/can/can_bus.hpp"

namespace nbvscout::test {

inline std::int64_t realtime_ns() {
  timespec ts{};
  clock_gettime(CLOCK_REALTIME, &ts);
  return static_cast<std::int64_t>(ts.tv_sec) * 1'000'000'000 + ts.tv_nsec;
}

inline core::CanFrame make_frame(std::uint32_t id, std::uint8_t len, std::uint8_t seed) {
  core::CanFrame f;
  f.id = id;
  f.len = len;
  for (std::uint8_t i = 0; i < len; ++i) f.data[i] = static_cast<std::uint8_t>(seed + 17 * i);
  return f;
}

inline core::CanFrame make_error_frame(std::uint32_t err_class, std::uint8_t ctrl) {
  core::CanFrame f;
  f.flags = core::CanFrame::kError;
  f.id = err_class;
  f.len = CAN_ERR_DLC;
  f.data[1] = ctrl;
  return f;
}

// Waits (polling the descriptor, at most `timeout_ms`) for the next receive
// result other than kEmpty.
inline hal::can::ReceiveStatus receive_within(hal::can::CanBus& bus, core::TimedCanFrame& out, int timeout_ms = 1000) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::milliseconds(timeout_ms);
  for (;;) {
    const hal::can::ReceiveStatus s = bus.receive(out);
    if (s != hal::can::ReceiveStatus::kEmpty) return s;
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - std::chrono::steady_clock::now());
    if (left.count() <= 0) return hal::can::ReceiveStatus::kEmpty;
    pollfd p{bus.poll_fd(), POLLIN, 0};
    (void)::poll(&p, 1, static_cast<int>(left.count()));
  }
}

template <typename Factory>
class CanBusContract : public ::testing::Test {
 protected:
  void SetUp() override {
    const std::string why = Factory::unavailable();
    if (!why.empty()) GTEST_SKIP() << why;
  }
  std::unique_ptr<hal::can::CanBus> open(std::vector<hal::can::CanFilter> filters = {}) {
    auto bus = Factory::open(std::span<const hal::can::CanFilter>(filters));
    EXPECT_NE(bus, nullptr);
    return bus;
  }
  // Drains anything already queued (other traffic from earlier tests).
  static void drain(hal::can::CanBus& bus) {
    core::TimedCanFrame f;
    while (bus.receive(f) != hal::can::ReceiveStatus::kEmpty) {
    }
  }
};

TYPED_TEST_SUITE_P(CanBusContract);

TYPED_TEST_P(CanBusContract, FrameReachesPeerWithItsBytesAndNotItsSender) {
  auto a = this->open();
  auto b = this->open();
  ASSERT_TRUE(a && b);
  const core::CanFrame sent = make_frame(0x181, 6, 3);
  ASSERT_EQ(a->send(sent), hal::can::SendStatus::kOk);
  core::TimedCanFrame got;
  ASSERT_EQ(receive_within(*b, got), hal::can::ReceiveStatus::kFrame);
  EXPECT_EQ(got.frame.id, sent.id);
  EXPECT_EQ(got.frame.len, sent.len);
  EXPECT_EQ(got.frame.flags, 0);
  EXPECT_EQ(got.frame.data, sent.data);
  EXPECT_EQ(receive_within(*a, got, 50), hal::can::ReceiveStatus::kEmpty) << "a frame came back to its sender";
  EXPECT_EQ(a->counters().tx_frames, 1U);
  EXPECT_EQ(b->counters().rx_frames, 1U);
}

TYPED_TEST_P(CanBusContract, EmptyReceiveReturnsAtOnce) {
  auto a = this->open();
  ASSERT_TRUE(a);
  core::TimedCanFrame got;
  const auto t0 = std::chrono::steady_clock::now();
  for (int i = 0; i < 100; ++i) ASSERT_EQ(a->receive(got), hal::can::ReceiveStatus::kEmpty);
  // 100 non-blocking reads; a blocking one would hang the test, so the wide
  // bound only catches a read that waits.
  EXPECT_LT(std::chrono::steady_clock::now() - t0, std::chrono::milliseconds(500));
}

TYPED_TEST_P(CanBusContract, FiltersSelectByIdAndMask) {
  auto a = this->open();
  auto b = this->open({{0x180, 0x780}, {0x701, 0x7FF}});
  ASSERT_TRUE(a && b);
  for (const std::uint32_t id : {0x201U, 0x181U, 0x702U, 0x1FFU, 0x000U, 0x701U}) {
    ASSERT_EQ(a->send(make_frame(id, 1, static_cast<std::uint8_t>(id))), hal::can::SendStatus::kOk);
  }
  std::vector<std::uint32_t> ids;
  core::TimedCanFrame got;
  while (receive_within(*b, got, 200) == hal::can::ReceiveStatus::kFrame) ids.push_back(got.frame.id);
  EXPECT_EQ(ids, (std::vector<std::uint32_t>{0x181, 0x1FF, 0x701}));
}

TYPED_TEST_P(CanBusContract, BurstKeepsOrder) {
  auto a = this->open();
  auto b = this->open();
  ASSERT_TRUE(a && b);
  for (std::uint8_t i = 0; i < 8; ++i) ASSERT_EQ(a->send(make_frame(0x280U + i, 8, i)), hal::can::SendStatus::kOk);
  core::TimedCanFrame got;
  for (std::uint8_t i = 0; i < 8; ++i) {
    ASSERT_EQ(receive_within(*b, got), hal::can::ReceiveStatus::kFrame);
    EXPECT_EQ(got.frame.id, 0x280U + i);
    EXPECT_EQ(got.frame.data[7], static_cast<std::uint8_t>(i + 17 * 7));
  }
}

TYPED_TEST_P(CanBusContract, ExtendedAndRemoteFramesKeepTheirFlags) {
  auto a = this->open();
  auto b = this->open();
  ASSERT_TRUE(a && b);
  core::CanFrame ext = make_frame(0x1ABCDEF0, 2, 9);
  ext.flags = core::CanFrame::kExtended;
  core::CanFrame rtr = make_frame(0x701, 0, 0);
  rtr.flags = core::CanFrame::kRemote;
  ASSERT_EQ(a->send(ext), hal::can::SendStatus::kOk);
  ASSERT_EQ(a->send(rtr), hal::can::SendStatus::kOk);
  core::TimedCanFrame got;
  ASSERT_EQ(receive_within(*b, got), hal::can::ReceiveStatus::kFrame);
  EXPECT_EQ(got.frame.id, 0x1ABCDEF0U);
  EXPECT_EQ(got.frame.flags, core::CanFrame::kExtended);
  ASSERT_EQ(receive_within(*b, got), hal::can::ReceiveStatus::kFrame);
  EXPECT_EQ(got.frame.id, 0x701U);
  EXPECT_EQ(got.frame.flags, core::CanFrame::kRemote);
}

TYPED_TEST_P(CanBusContract, ReceiveCarriesKernelTimestamp) {
  auto a = this->open();
  auto b = this->open();
  ASSERT_TRUE(a && b);
  const std::int64_t before = realtime_ns();
  ASSERT_EQ(a->send(make_frame(0x77, 1, 1)), hal::can::SendStatus::kOk);
  core::TimedCanFrame got;
  ASSERT_EQ(receive_within(*b, got), hal::can::ReceiveStatus::kFrame);
  const std::int64_t after = realtime_ns();
  // SO_TIMESTAMP has microsecond resolution: allow 1 us of rounding.
  EXPECT_GE(got.stamp_ns, before - 1000);
  EXPECT_LE(got.stamp_ns, after);
}

TYPED_TEST_P(CanBusContract, PollFdWakesOnAFrame) {
  auto a = this->open();
  auto b = this->open();
  ASSERT_TRUE(a && b);
  pollfd p{b->poll_fd(), POLLIN, 0};
  EXPECT_EQ(::poll(&p, 1, 0), 0);
  ASSERT_EQ(a->send(make_frame(0x80, 0, 0)), hal::can::SendStatus::kOk);
  p.revents = 0;
  EXPECT_EQ(::poll(&p, 1, 1000), 1);
  EXPECT_NE(p.revents & POLLIN, 0);
}

TYPED_TEST_P(CanBusContract, ErrorFramesDriveTheBusStateWhateverTheFilters) {
  auto controller = this->open();  // stands in for the CAN controller's error reports
  auto b = this->open({{0x181, 0x7FF}});
  ASSERT_TRUE(controller && b);
  core::TimedCanFrame got;
  EXPECT_EQ(b->state(), hal::can::BusState::kErrorActive);

  ASSERT_EQ(controller->send(make_error_frame(CAN_ERR_CRTL, CAN_ERR_CRTL_TX_WARNING)), hal::can::SendStatus::kOk);
  ASSERT_EQ(receive_within(*b, got), hal::can::ReceiveStatus::kBusEvent);
  EXPECT_EQ(b->state(), hal::can::BusState::kErrorWarning);

  ASSERT_EQ(controller->send(make_error_frame(CAN_ERR_CRTL, CAN_ERR_CRTL_RX_PASSIVE)), hal::can::SendStatus::kOk);
  ASSERT_EQ(receive_within(*b, got), hal::can::ReceiveStatus::kBusEvent);
  EXPECT_EQ(b->state(), hal::can::BusState::kErrorPassive);

  ASSERT_EQ(controller->send(make_error_frame(CAN_ERR_BUSOFF, 0)), hal::can::SendStatus::kOk);
  ASSERT_EQ(receive_within(*b, got), hal::can::ReceiveStatus::kBusEvent);
  EXPECT_EQ(b->state(), hal::can::BusState::kBusOff);
  EXPECT_EQ(b->send(make_frame(0x181, 1, 0)), hal::can::SendStatus::kBusOff);

  // A warning while bus-off does not leave bus-off; only a restart does.
  ASSERT_EQ(controller->send(make_error_frame(CAN_ERR_CRTL, CAN_ERR_CRTL_TX_WARNING)), hal::can::SendStatus::kOk);
  ASSERT_EQ(receive_within(*b, got), hal::can::ReceiveStatus::kBusEvent);
  EXPECT_EQ(b->state(), hal::can::BusState::kBusOff);

  ASSERT_EQ(controller->send(make_error_frame(CAN_ERR_RESTARTED, 0)), hal::can::SendStatus::kOk);
  ASSERT_EQ(receive_within(*b, got), hal::can::ReceiveStatus::kBusEvent);
  EXPECT_EQ(b->state(), hal::can::BusState::kErrorActive);
  EXPECT_EQ(b->send(make_frame(0x181, 1, 0)), hal::can::SendStatus::kOk);

  const hal::can::CanBusCounters& c = b->counters();
  EXPECT_EQ(c.error_frames, 5U);
  EXPECT_EQ(c.error_warnings, 1U);
  EXPECT_EQ(c.error_passives, 1U);
  EXPECT_EQ(c.bus_offs, 1U);
  EXPECT_EQ(c.restarts, 1U);
  EXPECT_EQ(c.tx_refused_bus_off, 1U);
  EXPECT_EQ(c.rx_frames, 0U);
}

REGISTER_TYPED_TEST_SUITE_P(CanBusContract, FrameReachesPeerWithItsBytesAndNotItsSender,
                            EmptyReceiveReturnsAtOnce, FiltersSelectByIdAndMask, BurstKeepsOrder,
                            ExtendedAndRemoteFramesKeepTheirFlags, ReceiveCarriesKernelTimestamp,
                            PollFdWakesOnAFrame, ErrorFramesDriveTheBusStateWhateverTheFilters);

}  // namespace nbvscout::test
