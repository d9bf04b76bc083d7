// Command: what the base asks of the robot. One message, one kind:
//   kStop            stop now
//   kWaypointPath    drive through waypoints (odometry frame); each carries
//                    the cruise speed of the segment that ends there
//   kRotate          turn in place by angle at rate
//   kView360         four scans 90 deg apart (turning at rate in between)
//   kSetSpeedMode    1, 5 or 30 scans/s (the sensor server of the paper)
//   kSetBatch        send N scans per request
//   kSetAveraging    sensor-side mean of n scans (LMS 0xB6), 1 = off
//   kSetContinuous   continuous scan output on/off
//   kRequestRawScan  send the next scan as a RawScan too
// The onboard side never acts on a command as received: command_clamp.hpp
// limits it first.
//
// Payload layout: varint command_id | u8 kind | kind's fields:
//   path: varint n (1..kMaxWaypoints), n x (zigzag dx, dy mm delta-coded
//         from the origin, varint speed mm/s); rotate: zigzag angle
//         (1e-5 rad), varint rate (1e-5 rad/s); view360: varint rate;
//   speed mode / averaging / continuous: u8; batch: varint.
//
// Memory: 0.8 KiB inline; codecs O(waypoints), caller's spans only.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <span>
#include <string_view>

#include "offboard_link/codec_status.hpp"

namespace nbvscout::link {

inline constexpr std::size_t kMaxWaypoints = 32;

enum class CommandKind : std::uint8_t {
  kStop = 0,
  kWaypointPath = 1,
  kRotate = 2,
  kView360 = 3,
  kSetSpeedMode = 4,
  kSetBatch = 5,
  kSetAveraging = 6,
  kSetContinuous = 7,
  kRequestRawScan = 8,
};

[[nodiscard]] constexpr bool is_motion(CommandKind k) noexcept {
  return k == CommandKind::kStop || k == CommandKind::kWaypointPath || k == CommandKind::kRotate ||
         k == CommandKind::kView360;
}

[[nodiscard]] std::string_view describe(CommandKind k) noexcept;

struct Waypoint {
  double x_m = 0.0;  // odometry frame
  double y_m = 0.0;
  double speed_m_s = 0.0;  // cruise speed on the segment ending here, >= 0
};

struct Command {
  std::uint32_t command_id = 0;
  CommandKind kind = CommandKind::kStop;
  std::uint8_t waypoint_count = 0;
  std::array<Waypoint, kMaxWaypoints> waypoints{};
  double angle_rad = 0.0;  // kRotate
  double rate_rad_s = 0.0;  // kRotate, kView360: turn rate, > 0
  std::uint8_t scans_per_s = 0;  // kSetSpeedMode: 1, 5 or 30
  std::uint16_t batch = 0;       // kSetBatch
  std::uint8_t averaging = 0;    // kSetAveraging
  bool continuous = false;       // kSetContinuous
};

EncodeResult encode_command(const Command& command, std::span<std::uint8_t> out) noexcept;
CodecStatus decode_command(std::span<const std::uint8_t> in, Command& command) noexcept;

}  // namespace nbvscout::link
