// The CanBus contract on the virtual bus, plus what only the virtual bus has:
// slots, a full bus, malformed datagrams.
#include "hal/can/virtual_can_bus.hpp"

#include <gtest/gtest.h>
#include <sys/socket.h>
#include <sys/un.h>
#include <unistd.h>

#include <atomic>
#include <cstddef>
#include <cstring>
#include <string>

#include "tests/hal/can/can_bus_contract.hpp"

namespace nbvscout::test {
namespace {

// One bus name per test, so tests (and parallel ctest processes) never share a bus.
std::string current_bus_name() {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  return "test-" + std::to_string(::getpid()) + "-" + info->name();
}

struct VirtualFactory {
  static std::string unavailable() { return {}; }
  static std::unique_ptr<hal::can::CanBus> open(std::span<const hal::can::CanFilter> filters) {
    auto bus = std::make_unique<hal::can::VirtualCanBus>();
    const auto s = bus->open(current_bus_name(), filters);
    if (s != hal::can::VirtualCanBus::OpenStatus::kOk) {
      ADD_FAILURE() << hal::can::describe(s);
      return nullptr;
    }
    return bus;
  }
};

INSTANTIATE_TYPED_TEST_SUITE_P(Virtual, CanBusContract, VirtualFactory);

TEST(VirtualCanBus, SlotsFillUpAndFreeOnClose) {
  std::array<hal::can::VirtualCanBus, hal::can::VirtualCanBus::kSlots> buses;
  for (std::size_t i = 0; i < buses.size(); ++i) {
    ASSERT_EQ(buses[i].open(current_bus_name(), {}), hal::can::VirtualCanBus::OpenStatus::kOk);
    EXPECT_EQ(buses[i].slot(), i);
  }
  hal::can::VirtualCanBus extra;
  EXPECT_EQ(extra.open(current_bus_name(), {}), hal::can::VirtualCanBus::OpenStatus::kBusFull);
  buses[5].close();
  EXPECT_EQ(extra.open(current_bus_name(), {}), hal::can::VirtualCanBus::OpenStatus::kOk);
  EXPECT_EQ(extra.slot(), 5U);
}

TEST(VirtualCanBus, RejectsBadConfiguration) {
  hal::can::VirtualCanBus bus;
  EXPECT_EQ(bus.open("", {}), hal::can::VirtualCanBus::OpenStatus::kBadName);
  EXPECT_EQ(bus.open(std::string(100, 'x'), {}), hal::can::VirtualCanBus::OpenStatus::kBadName);
  std::array<hal::can::CanFilter, hal::can::VirtualCanBus::kMaxFilters + 1> filters{};
  EXPECT_EQ(bus.open("x", filters), hal::can::VirtualCanBus::OpenStatus::kTooManyFilters);
  EXPECT_FALSE(bus.is_open());
  EXPECT_EQ(bus.send(make_frame(1, 0, 0)), hal::can::SendStatus::kDown);
}

TEST(VirtualCanBus, MalformedDatagramIsCountedAndSurvived) {
  hal::can::VirtualCanBus bus;
  hal::can::VirtualCanBus peer;
  ASSERT_EQ(bus.open(current_bus_name(), {}), hal::can::VirtualCanBus::OpenStatus::kOk);
  ASSERT_EQ(peer.open(current_bus_name(), {}), hal::can::VirtualCanBus::OpenStatus::kOk);
  // A stranger writes 5 bytes to the bus's slot.
  const int fd = ::socket(AF_UNIX, SOCK_DGRAM, 0);
  ASSERT_GE(fd, 0);
  sockaddr_un a{};
  a.sun_family = AF_UNIX;
  const std::string path = "nbvscout-vcan/" + current_bus_name() + "/0";
  std::memcpy(a.sun_path + 1, path.data(), path.size());
  const auto len = static_cast<socklen_t>(offsetof(sockaddr_un, sun_path) + 1 + path.size());
  ASSERT_EQ(::sendto(fd, "hello", 5, 0, reinterpret_cast<sockaddr*>(&a), len), 5);
  ::close(fd);
  ASSERT_EQ(peer.send(make_frame(0x123, 2, 1)), hal::can::SendStatus::kOk);
  core::TimedCanFrame got;
  EXPECT_EQ(bus.receive(got), hal::can::ReceiveStatus::kError);
  EXPECT_EQ(bus.counters().rx_errors, 1U);
  ASSERT_EQ(receive_within(bus, got), hal::can::ReceiveStatus::kFrame);
  EXPECT_EQ(got.frame.id, 0x123U);
}

TEST(VirtualCanBus, PeerWithFullQueueLosesFramesCountedBySender) {
  hal::can::VirtualCanBus sender;
  hal::can::VirtualCanBus sleeper;
  ASSERT_EQ(sender.open(current_bus_name(), {}), hal::can::VirtualCanBus::OpenStatus::kOk);
  ASSERT_EQ(sleeper.open(current_bus_name(), {}), hal::can::VirtualCanBus::OpenStatus::kOk);
  for (int i = 0; i < 200; ++i) ASSERT_EQ(sender.send(make_frame(0x100, 1, 0)), hal::can::SendStatus::kOk);
  int received = 0;
  core::TimedCanFrame got;
  while (sleeper.receive(got) == hal::can::ReceiveStatus::kFrame) ++received;
  EXPECT_GT(received, 0);
  EXPECT_EQ(static_cast<std::uint64_t>(received) + sender.counters().rx_dropped, 200U);
}

}  // namespace
}  // namespace nbvscout::test
