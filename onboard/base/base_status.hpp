// BaseStatus: what the base controller reports to the robot's status (and
// from there to the offboard planner): the life-cycle state, why motion is
// halted, pose and speeds, each drive's CANopen/CiA 402 state, and a counter
// for every safety case and protocol error.
//
// Memory: ~300 bytes, plain data.
#pragma once

#include <cstdint>

#include "core/pose2.hpp"
#include "onboard/base/twist2d.hpp"
#include "onboard/canopen/cia402.hpp"
#include "onboard/canopen/heartbeat_consumer.hpp"
#include "onboard/canopen/nmt.hpp"

namespace nbvscout::base {

enum class BaseState : std::uint8_t {
  kUnconfigured,
  kBringUp,       // NMT reset, SDO configuration, NMT start
  kReady,         // drives operational, no motion
  kEnabling,      // CiA 402 shutdown / switch on / enable operation in progress
  kMoving,
  kStopping,      // controlled stop (command timeout or stop command)
  kHalted,        // latched safety stop; a new motion command re-enables
  kNoData,        // drives alive but no process data: controlled stop
  kBusOff,        // CAN controller bus-off: nothing can be sent
  kReconnecting,  // bus back, waiting for both drives' heartbeats
  kFault,         // bring-up failed (SDO abort, retries exhausted): needs configure()
};

enum class HaltReason : std::uint8_t { kNone, kHeartbeatLoss, kDriveFault, kBusOff, kNoData };

enum class BusHealth : std::uint8_t { kOk, kErrorPassive, kBusOff };

struct DriveStatus {
  std::uint8_t node_id = 0;
  canopen::cia402::State cia402 = canopen::cia402::State::kUnknown;
  canopen::HeartbeatConsumer::State heartbeat = canopen::HeartbeatConsumer::State::kWaiting;
  std::uint16_t statusword = 0;
  std::uint16_t controlword = 0;
  std::int32_t position = 0;          // counts
  std::int32_t velocity = 0;          // counts/s, measured
  std::int32_t target_velocity = 0;   // counts/s, commanded
  bool operational = false;           // NMT operational and configured
};

struct SafetyCounters {
  std::uint64_t command_timeouts = 0;  // no motion command for command_timeout_s: controlled stop
  std::uint64_t heartbeat_losses = 0;  // a drive's heartbeat missing: quick stop of both
  std::uint64_t drive_faults = 0;      // a drive reported fault: stop
  std::uint64_t bus_offs = 0;          // CAN bus-off: stop, recover, wait for a new command
  std::uint64_t nodata_events = 0;     // no TPDO for nodata_periods: controlled stop
  std::uint64_t rejected_commands = 0; // commands refused (halt cause still present, bad path)
};

struct ProtocolCounters {
  std::uint64_t sdo_timeouts = 0;
  std::uint64_t sdo_aborts = 0;
  std::uint64_t boot_retries = 0;
  std::uint64_t unexpected_boots = 0;
  std::uint64_t bad_frames = 0;
  std::uint64_t unknown_frames = 0;
  std::uint64_t emergencies = 0;
  std::uint64_t tx_dropped = 0;  // frames the bus refused
};

struct BaseStatus {
  BaseState state = BaseState::kUnconfigured;
  HaltReason halt_reason = HaltReason::kNone;
  BusHealth bus = BusHealth::kOk;
  core::Pose2 pose;               // odometry
  Twist2D measured;          // from the drives' velocity actual
  Twist2D commanded;         // after the limiter
  DriveStatus left;
  DriveStatus right;
  SafetyCounters safety;
  ProtocolCounters protocol;
  std::uint64_t ticks = 0;
};

}  // namespace nbvscout::base
