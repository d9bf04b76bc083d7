// The CanBus contract on real SocketCAN. It needs a kernel with CAN and a
// vcan interface (NBVSCOUT_CAN_INTERFACE, default vcan0): the canvm VM
// provides both. Elsewhere every test is skipped with the reason.
#include "hal/can/socket_can_bus.hpp"

#include <gtest/gtest.h>
#include <sys/socket.h>
#include <linux/can.h>
#include <unistd.h>

#include <cstdlib>
#include <string>

#include "tests/hal/can/can_bus_contract.hpp"

namespace nbvscout::test {
namespace {

std::string interface_name() {
  const char* env = std::getenv("NBVSCOUT_CAN_INTERFACE");
  return env != nullptr ? env : "vcan0";
}

struct SocketCanFactory {
  // Empty when usable. Where CAN is required (the VM sets
  // NBVSCOUT_REQUIRE_CAN) an unusable bus fails the test instead of skipping.
  static std::string unavailable() {
    hal::can::SocketCanBus probe;
    const auto s = probe.open(interface_name(), {});
    if (s == hal::can::SocketCanBus::OpenStatus::kOk) return {};
    const std::string why = std::string("SocketCAN on ") + interface_name() + " unavailable: " + hal::can::describe(s);
    if (std::getenv("NBVSCOUT_REQUIRE_CAN") != nullptr) {
      ADD_FAILURE() << why;
      return {};
    }
    return why;
  }
  static std::unique_ptr<hal::can::CanBus> open(std::span<const hal::can::CanFilter> filters) {
    auto bus = std::make_unique<hal::can::SocketCanBus>();
    const auto s = bus->open(interface_name(), filters);
    if (s != hal::can::SocketCanBus::OpenStatus::kOk) {
      ADD_FAILURE() << hal::can::describe(s);
      return nullptr;
    }
    return bus;
  }
};

INSTANTIATE_TYPED_TEST_SUITE_P(SocketCan, CanBusContract, SocketCanFactory);

TEST(SocketCanBus, ClearErrorsForBadConfiguration) {
  hal::can::SocketCanBus bus;
  EXPECT_EQ(bus.open("", {}), hal::can::SocketCanBus::OpenStatus::kBadInterfaceName);
  EXPECT_EQ(bus.open("a-name-longer-than-ifnamsiz", {}), hal::can::SocketCanBus::OpenStatus::kBadInterfaceName);
  std::array<hal::can::CanFilter, hal::can::SocketCanBus::kMaxFilters + 1> filters{};
  EXPECT_EQ(bus.open("vcan0", filters), hal::can::SocketCanBus::OpenStatus::kTooManyFilters);
  const auto s = bus.open("nbvnosuch0", {});
  // Without CAN in the kernel the socket itself fails first.
  EXPECT_TRUE(s == hal::can::SocketCanBus::OpenStatus::kNoSuchInterface ||
              s == hal::can::SocketCanBus::OpenStatus::kNoCanSupport)
      << hal::can::describe(s);
  EXPECT_FALSE(bus.is_open());
  EXPECT_EQ(bus.send(make_frame(1, 0, 0)), hal::can::SendStatus::kDown);
}

}  // namespace
}  // namespace nbvscout::test
