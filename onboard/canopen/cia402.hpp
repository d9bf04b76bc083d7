// CiA 402 (IEC 61800-7-201) drive profile: the power state machine seen
// through the statusword (0x6041) and driven by the controlword (0x6040).
//
// decode_state() applies the standard's bit masks (0x4F / 0x6F) to a
// statusword. Controlword commands are the standard's: shutdown 0x06,
// switch on 0x07, enable operation 0x0F, disable voltage 0x00, quick stop
// 0x02, fault reset 0x80 (acted on at the rising edge of bit 7).
// enable_command() is the master's step toward Operation enabled: it picks
// the one command that moves the drive a state closer (fault reset from
// Fault; shutdown, switch on, enable operation along the normal path; disable
// voltage out of Quick stop active), so the caller sends it each cycle until
// the statusword says Operation enabled. Also the object indices used by
// profile velocity mode (mode 3).
//
// Complexity: O(1), no state.
#pragma once

#include <cstdint>
#include <string_view>

namespace nbvscout::canopen::cia402 {

namespace object {
inline constexpr std::uint16_t kControlword = 0x6040;
inline constexpr std::uint16_t kStatusword = 0x6041;
inline constexpr std::uint16_t kModesOfOperation = 0x6060;
inline constexpr std::uint16_t kModesOfOperationDisplay = 0x6061;
inline constexpr std::uint16_t kPositionActual = 0x6064;
inline constexpr std::uint16_t kVelocityActual = 0x606C;
inline constexpr std::uint16_t kProfileAcceleration = 0x6083;
inline constexpr std::uint16_t kProfileDeceleration = 0x6084;
inline constexpr std::uint16_t kQuickStopDeceleration = 0x6085;
inline constexpr std::uint16_t kTargetVelocity = 0x60FF;
inline constexpr std::uint16_t kDeviceType = 0x1000;
inline constexpr std::uint16_t kErrorRegister = 0x1001;
inline constexpr std::uint16_t kConsumerHeartbeat = 0x1016;
inline constexpr std::uint16_t kProducerHeartbeat = 0x1017;
inline constexpr std::uint16_t kTpdo1Communication = 0x1800;
inline constexpr std::uint16_t kTpdo2Communication = 0x1801;
}  // namespace object

inline constexpr std::int8_t kProfileVelocityMode = 3;

namespace controlword {
inline constexpr std::uint16_t kDisableVoltage = 0x0000;
inline constexpr std::uint16_t kQuickStop = 0x0002;
inline constexpr std::uint16_t kShutdown = 0x0006;
inline constexpr std::uint16_t kSwitchOn = 0x0007;
inline constexpr std::uint16_t kEnableOperation = 0x000F;
inline constexpr std::uint16_t kFaultReset = 0x0080;
}  // namespace controlword

namespace statusword {
inline constexpr std::uint16_t kReadyToSwitchOn = 1U << 0U;
inline constexpr std::uint16_t kSwitchedOn = 1U << 1U;
inline constexpr std::uint16_t kOperationEnabled = 1U << 2U;
inline constexpr std::uint16_t kFault = 1U << 3U;
inline constexpr std::uint16_t kVoltageEnabled = 1U << 4U;
inline constexpr std::uint16_t kQuickStopOff = 1U << 5U;  // 0 while a quick stop is active
inline constexpr std::uint16_t kSwitchOnDisabled = 1U << 6U;
inline constexpr std::uint16_t kRemote = 1U << 9U;
}  // namespace statusword

enum class State : std::uint8_t {
  kNotReadyToSwitchOn,
  kSwitchOnDisabled,
  kReadyToSwitchOn,
  kSwitchedOn,
  kOperationEnabled,
  kQuickStopActive,
  kFaultReactionActive,
  kFault,
  kUnknown,
};

[[nodiscard]] constexpr State decode_state(std::uint16_t sw) noexcept {
  if ((sw & 0x4FU) == 0x00U) return State::kNotReadyToSwitchOn;
  if ((sw & 0x4FU) == 0x40U) return State::kSwitchOnDisabled;
  if ((sw & 0x4FU) == 0x0FU) return State::kFaultReactionActive;
  if ((sw & 0x4FU) == 0x08U) return State::kFault;
  if ((sw & 0x6FU) == 0x21U) return State::kReadyToSwitchOn;
  if ((sw & 0x6FU) == 0x23U) return State::kSwitchedOn;
  if ((sw & 0x6FU) == 0x27U) return State::kOperationEnabled;
  if ((sw & 0x6FU) == 0x07U) return State::kQuickStopActive;
  return State::kUnknown;
}

// The statusword bits 0..6 that a drive reports in each state (the other bits
// are the drive's own: remote, target reached, ...).
[[nodiscard]] constexpr std::uint16_t state_bits(State s) noexcept {
  switch (s) {
    case State::kNotReadyToSwitchOn:
      return 0x00;
    case State::kSwitchOnDisabled:
      return 0x40;
    case State::kReadyToSwitchOn:
      return 0x21;
    case State::kSwitchedOn:
      return 0x23;
    case State::kOperationEnabled:
      return 0x27;
    case State::kQuickStopActive:
      return 0x07;
    case State::kFaultReactionActive:
      return 0x0F;
    case State::kFault:
      return 0x08;
    case State::kUnknown:
      break;
  }
  return 0x00;
}

// The controlword that moves a drive in state `s` one step toward Operation
// enabled. `previous` is the last controlword sent: a fault reset needs a
// rising edge of bit 7, so from Fault the answer alternates 0x00 / 0x80.
[[nodiscard]] constexpr std::uint16_t enable_command(State s, std::uint16_t previous) noexcept {
  switch (s) {
    case State::kFault:
      return (previous & controlword::kFaultReset) != 0 ? controlword::kDisableVoltage
                                                        : controlword::kFaultReset;
    case State::kSwitchOnDisabled:
      return controlword::kShutdown;
    case State::kReadyToSwitchOn:
      return controlword::kSwitchOn;
    case State::kSwitchedOn:
    case State::kOperationEnabled:
      return controlword::kEnableOperation;
    case State::kQuickStopActive:
      return controlword::kDisableVoltage;
    case State::kNotReadyToSwitchOn:
    case State::kFaultReactionActive:
    case State::kUnknown:
      break;
  }
  return controlword::kDisableVoltage;
}

[[nodiscard]] constexpr std::string_view name(State s) noexcept {
  switch (s) {
    case State::kNotReadyToSwitchOn:
      return "not ready to switch on";
    case State::kSwitchOnDisabled:
      return "switch on disabled";
    case State::kReadyToSwitchOn:
      return "ready to switch on";
    case State::kSwitchedOn:
      return "switched on";
    case State::kOperationEnabled:
      return "operation enabled";
    case State::kQuickStopActive:
      return "quick stop active";
    case State::kFaultReactionActive:
      return "fault reaction active";
    case State::kFault:
      return "fault";
    case State::kUnknown:
      break;
  }
  return "unknown";
}

}  // namespace nbvscout::canopen::cia402
