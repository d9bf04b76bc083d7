// CanBus: the contract every CAN transport of the robot PC fulfils.
//
// Two implementations: SocketCanBus (Linux CAN_RAW on a named interface) and
// VirtualCanBus (processes on one machine, for kernels without CAN). The
// contract, tested on both by tests/hal/can/can_bus_contract.hpp:
//   - send() and receive() never block; an empty receive queue is kEmpty, a
//     full send queue kWouldBlock;
//   - a frame sent by one endpoint reaches every other open endpoint on the
//     same bus whose receive filters match it ((id & mask) == (filter.id &
//     mask) for any filter; no filters means everything), in order, with the
//     kernel's receive time, and never comes back to its sender;
//   - error frames (the controller's CAN_ERR_* reports, whatever the
//     filters) are not handed out as data: they move state() through
//     error active / warning / passive / bus-off, and receive() says
//     kBusEvent so the caller looks at state(); a "restarted" report brings
//     the bus back to error active and is counted;
//   - while state() is kBusOff, send() refuses with kBusOff;
//   - every failure is counted in counters().
// The file descriptor stays inside; poll_fd() exists only so that an executor
// can wait on it.
//
// Complexity: send and receive are one system call each (the virtual bus
// sends one datagram per peer slot, at most VirtualCanBus::kSlots).
#pragma once

#include <cstdint>

#include "core/can_frame.hpp"

namespace nbvscout::hal::can {

enum class BusState : std::uint8_t { kErrorActive, kErrorWarning, kErrorPassive, kBusOff };

enum class [[nodiscard]] SendStatus : std::uint8_t { kOk, kWouldBlock, kBusOff, kDown, kError };
enum class [[nodiscard]] ReceiveStatus : std::uint8_t { kFrame, kEmpty, kBusEvent, kError };

struct CanFilter {
  std::uint32_t id = 0;
  std::uint32_t mask = 0;
};

struct CanBusCounters {
  std::uint64_t tx_frames = 0;
  std::uint64_t tx_would_block = 0;
  std::uint64_t tx_refused_bus_off = 0;
  std::uint64_t tx_errors = 0;
  std::uint64_t rx_frames = 0;
  std::uint64_t rx_errors = 0;       // failed reads and malformed frames
  std::uint64_t rx_dropped = 0;      // frames the kernel dropped (SO_RXQ_OVFL), or peers' full queues
  std::uint64_t error_frames = 0;    // every error frame received
  std::uint64_t error_warnings = 0;  // entries into error warning
  std::uint64_t error_passives = 0;  // entries into error passive
  std::uint64_t bus_offs = 0;        // entries into bus-off
  std::uint64_t restarts = 0;        // "controller restarted" reports
};

class CanBus {
 public:
  CanBus() = default;
  CanBus(const CanBus&) = delete;
  CanBus& operator=(const CanBus&) = delete;
  virtual ~CanBus() = default;

  virtual SendStatus send(const core::CanFrame& frame) noexcept = 0;
  // kFrame fills `out`; kBusEvent fills `out` with the error frame.
  virtual ReceiveStatus receive(core::TimedCanFrame& out) noexcept = 0;
  [[nodiscard]] virtual BusState state() const noexcept = 0;
  [[nodiscard]] virtual const CanBusCounters& counters() const noexcept = 0;
  [[nodiscard]] virtual int poll_fd() const noexcept = 0;
};

}  // namespace nbvscout::hal::can
