// BaseLoop: one control period of the base, between a hal::can::CanBus and the
// BaseController: drain the bus (at most kMaxFramesPerTick frames, so a
// babbling node cannot stall the loop), pass the bus's error state on, run
// update(), and send what write() produced. The loop's timing (the 50 Hz
// wake-up) belongs to the executor that calls tick(); nothing here waits.
//
// Memory: one TxQueue (16 frames) on the stack per tick.
// Complexity: O(frames received + frames sent) per tick, both bounded.
#pragma once

#include <cstddef>
#include <cstdint>

#include "hal/can/can_bus.hpp"
#include "onboard/base/base_controller.hpp"

namespace nbvscout::base {

struct LoopCounters {
  std::uint64_t rx_frames = 0;
  std::uint64_t tx_frames = 0;
  std::uint64_t rx_errors = 0;
  std::uint64_t rx_budget_exhausted = 0;  // ticks that left frames queued
};

class BaseLoop {
 public:
  static constexpr std::size_t kMaxFramesPerTick = 64;

  BaseLoop(hal::can::CanBus& bus, BaseController& controller) noexcept : bus_(&bus), controller_(&controller) {}

  void tick(std::int64_t now_ns) noexcept {
    core::TimedCanFrame frame;
    std::size_t n = 0;
    for (; n < kMaxFramesPerTick; ++n) {
      const hal::can::ReceiveStatus s = bus_->receive(frame);
      if (s == hal::can::ReceiveStatus::kEmpty) break;
      if (s == hal::can::ReceiveStatus::kFrame) {
        ++counters_.rx_frames;
        controller_->read(frame.frame, now_ns);
      } else if (s == hal::can::ReceiveStatus::kError) {
        ++counters_.rx_errors;
      }
    }
    if (n == kMaxFramesPerTick) ++counters_.rx_budget_exhausted;
    controller_->set_bus_health(health(bus_->state()));
    controller_->update(now_ns);
    TxQueue out;
    controller_->write(out);
    for (const core::CanFrame& f : out) {
      if (bus_->send(f) == hal::can::SendStatus::kOk) {
        ++counters_.tx_frames;
      } else {
        controller_->note_tx_dropped();
      }
    }
  }

  [[nodiscard]] const LoopCounters& counters() const noexcept { return counters_; }

 private:
  static BusHealth health(hal::can::BusState s) noexcept {
    switch (s) {
      case hal::can::BusState::kBusOff:
        return BusHealth::kBusOff;
      case hal::can::BusState::kErrorPassive:
        return BusHealth::kErrorPassive;
      case hal::can::BusState::kErrorActive:
      case hal::can::BusState::kErrorWarning:
        break;
    }
    return BusHealth::kOk;
  }

  hal::can::CanBus* bus_;
  BaseController* controller_;
  LoopCounters counters_{};
};

}  // namespace nbvscout::base
