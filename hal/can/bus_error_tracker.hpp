// BusErrorTracker: turns SocketCAN error frames (linux/can/error.h) into the
// controller's fault-confinement state, as ISO 11898-1 defines it: error
// active -> warning (an error counter >= 96) -> passive (>= 128) -> bus-off
// (TEC > 255), and back to error active when the controller is restarted
// (CAN_ERR_RESTARTED, after the interface's restart-ms) or reports
// CAN_ERR_CRTL_ACTIVE. Bus-off is left only by a restart. Both bus
// implementations feed it, so they report errors identically.
//
// Memory: one BusState and a pointer to the owner's counters.
// Complexity: O(1) per error frame.
#pragma once

#include <linux/can/error.h>

#include <cstdint>

#include "core/can_frame.hpp"
#include "hal/can/can_bus.hpp"

namespace nbvscout::hal::can {

class BusErrorTracker {
 public:
  explicit BusErrorTracker(CanBusCounters& counters) noexcept : counters_(&counters) {}

  void on_error_frame(const core::CanFrame& f) noexcept {
    ++counters_->error_frames;
    const std::uint32_t err = f.id;
    if ((err & CAN_ERR_RESTARTED) != 0) {
      ++counters_->restarts;
      state_ = BusState::kErrorActive;
    }
    if ((err & CAN_ERR_BUSOFF) != 0) {
      if (state_ != BusState::kBusOff) ++counters_->bus_offs;
      state_ = BusState::kBusOff;
      return;
    }
    if ((err & CAN_ERR_CRTL) == 0 || state_ == BusState::kBusOff) return;
    const std::uint8_t ctrl = f.data[1];
    if ((ctrl & (CAN_ERR_CRTL_RX_PASSIVE | CAN_ERR_CRTL_TX_PASSIVE)) != 0) {
      if (state_ != BusState::kErrorPassive) ++counters_->error_passives;
      state_ = BusState::kErrorPassive;
    } else if ((ctrl & (CAN_ERR_CRTL_RX_WARNING | CAN_ERR_CRTL_TX_WARNING)) != 0) {
      if (state_ != BusState::kErrorWarning) ++counters_->error_warnings;
      state_ = BusState::kErrorWarning;
    } else if ((ctrl & CAN_ERR_CRTL_ACTIVE) != 0) {
      state_ = BusState::kErrorActive;
    }
    if ((ctrl & (CAN_ERR_CRTL_RX_OVERFLOW | CAN_ERR_CRTL_TX_OVERFLOW)) != 0) ++counters_->rx_dropped;
  }

  [[nodiscard]] BusState state() const noexcept { return state_; }
  void reset() noexcept { state_ = BusState::kErrorActive; }

 private:
  CanBusCounters* counters_;
  BusState state_ = BusState::kErrorActive;
};

}  // namespace nbvscout::hal::can
