// VirtualCanBus: the CanBus contract (can_bus.hpp) between processes on one
// machine, for kernels without CAN (this one: socket(PF_CAN) fails, vcan
// cannot be created). Tests and the drive emulator use it on such machines.
//
// A bus is a name (from config). Each endpoint binds a Unix datagram socket
// at the first free one of kSlots abstract addresses "\0nbvscout-vcan/<name>/<slot>"
// (abstract names vanish with their process, so nothing is left in the file
// system). send() puts the frame, in struct can_frame's 16-byte layout, to
// every other slot; empty slots refuse at once (ECONNREFUSED) and cost one
// system call. receive() reads one datagram with its SO_TIMESTAMP, applies
// the CAN_RAW filter rule in user space, and hands error frames to
// BusErrorTracker, exactly as SocketCanBus does. Differences from a real bus,
// stated plainly: there is no arbitration or bit timing, and a peer whose
// queue is full (net.unix.max_dgram_qlen datagrams, 10 by default) loses the
// frame (counted in the sender's rx_dropped) instead of it waiting on the wire.
//
// Memory: kSlots peer addresses (~1.8 KiB) and the filter table.
// Complexity: send O(kSlots) system calls, receive O(1) per datagram read.
#pragma once

#include <sys/socket.h>
#include <sys/un.h>

#include <array>
#include <cstdint>
#include <span>
#include <string_view>

#include "hal/can/bus_error_tracker.hpp"
#include "hal/can/can_bus.hpp"

namespace nbvscout::hal::can {

class VirtualCanBus final : public CanBus {
 public:
  static constexpr std::size_t kSlots = 16;
  static constexpr std::size_t kMaxFilters = 16;
  static constexpr std::size_t kMaxNameLength = 64;
  enum class [[nodiscard]] OpenStatus : std::uint8_t { kOk, kBadName, kTooManyFilters, kSocket, kBusFull };

  VirtualCanBus() noexcept : tracker_(counters_) {}
  ~VirtualCanBus() override;

  OpenStatus open(std::string_view bus_name, std::span<const CanFilter> filters) noexcept;
  void close() noexcept;
  [[nodiscard]] bool is_open() const noexcept { return fd_ >= 0; }
  [[nodiscard]] std::size_t slot() const noexcept { return slot_; }

  SendStatus send(const core::CanFrame& frame) noexcept override;
  ReceiveStatus receive(core::TimedCanFrame& out) noexcept override;
  [[nodiscard]] BusState state() const noexcept override { return tracker_.state(); }
  [[nodiscard]] const CanBusCounters& counters() const noexcept override { return counters_; }
  [[nodiscard]] int poll_fd() const noexcept override { return fd_; }

 private:
  [[nodiscard]] bool accepts(const core::CanFrame& f) const noexcept;

  std::array<sockaddr_un, kSlots> peers_{};
  std::array<socklen_t, kSlots> peer_lengths_{};
  std::array<CanFilter, kMaxFilters> filters_{};
  std::size_t filter_count_ = 0;
  CanBusCounters counters_{};
  BusErrorTracker tracker_;
  std::size_t slot_ = 0;
  int fd_ = -1;
};

[[nodiscard]] const char* describe(VirtualCanBus::OpenStatus s) noexcept;

}  // namespace nbvscout::hal::can
