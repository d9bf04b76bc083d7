// EmulatorNode: connects a DriveEmulator to a hal::can::CanBus. pump() reads every
// queued frame into the emulator (each at the time of the call: frames are
// handled as they are read, which is how a drive's firmware sees them),
// advances it to `now`, and sends what the drives produced. The caller runs
// pump() at about 1 kHz (the emulator binary polls the bus descriptor with a
// 1 ms timeout).
//
// Simulation code: may allocate. Complexity: O(frames) per pump.
#pragma once

#include <cstdint>

#include "hal/can/can_bus.hpp"
#include "sim/drive_emulator/drive_emulator.hpp"

namespace nbvscout::drive_emulator {

class EmulatorNode {
 public:
  EmulatorNode(hal::can::CanBus& bus, DriveEmulator& emulator) : bus_(&bus), emulator_(&emulator) {}

  void power_on(std::int64_t now_ns) {
    emulator_->power_on(now_ns, out_);
    flush();
  }

  void pump(std::int64_t now_ns) {
    core::TimedCanFrame f;
    for (;;) {
      const hal::can::ReceiveStatus s = bus_->receive(f);
      if (s == hal::can::ReceiveStatus::kEmpty || s == hal::can::ReceiveStatus::kError) break;
      if (s == hal::can::ReceiveStatus::kFrame) {
        ++rx_frames_;
        emulator_->on_frame(f.frame, now_ns, out_);
      }
    }
    emulator_->advance(now_ns, out_);
    flush();
  }

  [[nodiscard]] std::uint64_t rx_frames() const { return rx_frames_; }
  [[nodiscard]] std::uint64_t tx_frames() const { return tx_frames_; }
  [[nodiscard]] std::uint64_t tx_failures() const { return tx_failures_; }

 private:
  void flush() {
    for (const core::CanFrame& f : out_) {
      if (bus_->send(f) == hal::can::SendStatus::kOk) {
        ++tx_frames_;
      } else {
        ++tx_failures_;
      }
    }
    out_.clear();
  }

  hal::can::CanBus* bus_;
  DriveEmulator* emulator_;
  DriveEmulator::Frames out_;
  std::uint64_t rx_frames_ = 0;
  std::uint64_t tx_frames_ = 0;
  std::uint64_t tx_failures_ = 0;
};

}  // namespace nbvscout::drive_emulator
