// SocketCanBus: the CanBus contract (can_bus.hpp) on Linux SocketCAN, a
// CAN_RAW socket bound to one named interface (the name comes from config).
//
// open() creates the socket non-blocking, installs the receive filters
// (CAN_RAW_FILTER), subscribes to every error class (CAN_RAW_ERR_FILTER =
// CAN_ERR_MASK), and enables kernel receive timestamps (SO_TIMESTAMP) and
// the drop counter (SO_RXQ_OVFL). Error frames go to BusErrorTracker. Local
// loopback stays on (other sockets on the machine see our frames, as on a
// real bus) and our own frames are not received back (the kernel default).
// open() happens at configuration; after it, nothing allocates.
//
// Memory: the filter table (kMaxFilters entries) and counters, ~300 bytes.
// Complexity: send/receive one system call each, O(1).
#pragma once

#include <cstdint>
#include <span>
#include <string_view>

#include "hal/can/bus_error_tracker.hpp"
#include "hal/can/can_bus.hpp"

namespace nbvscout::hal::can {

class SocketCanBus final : public CanBus {
 public:
  static constexpr std::size_t kMaxFilters = 16;
  enum class [[nodiscard]] OpenStatus : std::uint8_t {
    kOk,
    kNoCanSupport,     // socket(PF_CAN) failed: the kernel has no CAN (or can-raw)
    kBadInterfaceName, // empty or longer than IFNAMSIZ - 1
    kNoSuchInterface,
    kTooManyFilters,
    kSocketOption,
    kBind,
  };

  SocketCanBus() noexcept : tracker_(counters_) {}
  ~SocketCanBus() override;

  OpenStatus open(std::string_view interface, std::span<const CanFilter> filters) noexcept;
  void close() noexcept;
  [[nodiscard]] bool is_open() const noexcept { return fd_ >= 0; }

  SendStatus send(const core::CanFrame& frame) noexcept override;
  ReceiveStatus receive(core::TimedCanFrame& out) noexcept override;
  [[nodiscard]] BusState state() const noexcept override { return tracker_.state(); }
  [[nodiscard]] const CanBusCounters& counters() const noexcept override { return counters_; }
  [[nodiscard]] int poll_fd() const noexcept override { return fd_; }

 private:
  CanBusCounters counters_{};
  BusErrorTracker tracker_;
  std::uint32_t kernel_drops_ = 0;
  int fd_ = -1;
};

[[nodiscard]] const char* describe(SocketCanBus::OpenStatus s) noexcept;

}  // namespace nbvscout::hal::can
