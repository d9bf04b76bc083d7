// Cia402Device: the drive side of the CiA 402 power state machine, as a
// drive's firmware runs it; the drive emulator uses it so that the master is
// tested against the standard's transitions and not against its own idea of
// them.
//
// on_controlword() applies the standard's transitions (numbers as in
// IEC 61800-7-201 figure 6): 2 shutdown, 3 switch on, 4 enable operation,
// 5 disable operation, 6/8 shutdown, 7/9/10/12 disable voltage, 11 quick
// stop, 15 fault reset (rising edge of bit 7), 16 enable operation out of
// Quick stop active. Commands that have no transition from the current state
// are ignored, as a drive does. raise_fault() is transition 13; the fault
// reaction (braking) ends with fault_reaction_done(), transition 14. Power-on
// goes straight through transition 1 to Switch on disabled.
//
// Memory: 4 bytes. Complexity: O(1) per call.
#pragma once

#include <cstdint>

#include "onboard/canopen/cia402.hpp"

namespace nbvscout::canopen::cia402 {

class Cia402Device {
 public:
  [[nodiscard]] State state() const noexcept { return state_; }
  [[nodiscard]] std::uint16_t statusword() const noexcept {
    const bool powered = state_ == State::kSwitchedOn || state_ == State::kOperationEnabled ||
                         state_ == State::kQuickStopActive;
    return static_cast<std::uint16_t>(state_bits(state_) | statusword::kRemote |
                                      (powered ? statusword::kVoltageEnabled : 0U));
  }

  void on_controlword(std::uint16_t cw) noexcept {
    const bool reset_edge = (cw & controlword::kFaultReset) != 0 && (previous_ & controlword::kFaultReset) == 0;
    previous_ = cw;
    const bool disable_voltage = (cw & 0x02U) == 0;
    const bool quick_stop = !disable_voltage && (cw & 0x04U) == 0;
    const bool shutdown = (cw & 0x87U) == 0x06U;
    const bool switch_on = (cw & 0x8FU) == 0x07U;
    const bool enable = (cw & 0x8FU) == 0x0FU;
    switch (state_) {
      case State::kFault:
        if (reset_edge) state_ = State::kSwitchOnDisabled;
        return;
      case State::kSwitchOnDisabled:
        if (shutdown) state_ = State::kReadyToSwitchOn;
        return;
      case State::kReadyToSwitchOn:
        if (switch_on) state_ = State::kSwitchedOn;
        else if (enable) state_ = State::kOperationEnabled;
        else if (disable_voltage || quick_stop) state_ = State::kSwitchOnDisabled;
        return;
      case State::kSwitchedOn:
        if (enable) state_ = State::kOperationEnabled;
        else if (shutdown) state_ = State::kReadyToSwitchOn;
        else if (disable_voltage || quick_stop) state_ = State::kSwitchOnDisabled;
        return;
      case State::kOperationEnabled:
        if (switch_on) state_ = State::kSwitchedOn;
        else if (shutdown) state_ = State::kReadyToSwitchOn;
        else if (disable_voltage) state_ = State::kSwitchOnDisabled;
        else if (quick_stop) state_ = State::kQuickStopActive;
        return;
      case State::kQuickStopActive:
        if (disable_voltage) state_ = State::kSwitchOnDisabled;
        else if (enable) state_ = State::kOperationEnabled;
        return;
      case State::kNotReadyToSwitchOn:
      case State::kFaultReactionActive:
      case State::kUnknown:
        return;
    }
  }

  void raise_fault() noexcept {
    if (state_ != State::kFault) state_ = State::kFaultReactionActive;
  }
  void fault_reaction_done() noexcept {
    if (state_ == State::kFaultReactionActive) state_ = State::kFault;
  }
  void power_on() noexcept {
    state_ = State::kSwitchOnDisabled;
    previous_ = 0;
  }

 private:
  State state_ = State::kSwitchOnDisabled;
  std::uint16_t previous_ = 0;
};

}  // namespace nbvscout::canopen::cia402
