// Status: the robot's periodic report, also the link's heartbeat (the base
// acks every Status, so a silent link is noticed within the rx timeout).
//
// Payload layout: varint stamp (us) | zigzag odometry x, y (mm), theta
// (1e-5 rad) | zigzag speed (mm/s), turn rate (1e-5 rad/s) | u8 state |
// varint fault bits | varint counter count (<= kMaxStatusCounters) | that
// many varint counters. Counters are indexed by StatusCounter; a decoder
// keeps counters beyond the ones it knows, so the list can grow.
//
// Memory: 0.3 KiB inline; codecs O(counters), caller's spans only.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <span>

#include "core/pose2.hpp"
#include "offboard_link/codec_status.hpp"
#include "offboard_link/link_types.hpp"

namespace nbvscout::link {

inline constexpr std::size_t kMaxStatusCounters = 32;

enum class RobotState : std::uint8_t {
  kIdle = 0,
  kMoving = 1,
  kRotating = 2,
  kSensing = 3,
  kStopped = 4,  // stopped by a Stop command, the motion watchdog or the protective stop
  kFault = 5,
};

// Fault bits.
namespace fault {
inline constexpr std::uint32_t kLaserNoData = 1U << 0U;
inline constexpr std::uint32_t kLaserReconnecting = 1U << 1U;
inline constexpr std::uint32_t kBaseFault = 1U << 2U;
inline constexpr std::uint32_t kMotionWatchdog = 1U << 3U;
inline constexpr std::uint32_t kResendRingFull = 1U << 4U;
// The LMS's own status byte (the last byte of its telegrams) reports a
// warning or worse, implausible measured values or pollution.
inline constexpr std::uint32_t kLaserUnhealthy = 1U << 5U;
// The onboard protective stop holds the base: a return was inside the
// robot's disc swept along its commanded motion for its stopping distance
// (onboard/safety/protective_field.hpp); a new motion command whose first
// segment is clear releases it.
inline constexpr std::uint32_t kProtectiveStop = 1U << 6U;
}  // namespace fault

// Indices into Status::counters; the link client fills the link ones. New
// counters are only ever appended (a decoder keeps those it does not know).
enum class StatusCounter : std::uint8_t {
  kModelsQueued = 0,
  kModelsDroppedRingFull,
  kModelsAcked,
  kModelsResent,
  kFramesRejectedBadTag,
  kFramesRejectedOldSequence,
  kFramesRejectedBadHeader,
  kFramesRejectedUnknownType,
  kFramesRejectedBadPayload,
  kCommandsAccepted,
  kCommandsClamped,
  kCommandsRejected,
  kConnects,
  kConnectionLosses,
  // Filled by the onboard program (nbvscout-onboard): overruns of each task
  // of its schedule (onboard/runtime/schedule.hpp), then its other counters.
  kOverrunBaseControl,
  kOverrunSickIntake,
  kOverrunFit,
  kOverrunSensorServer,
  kOverrunLinkIo,
  kOverrunStatus,
  kScansReceived,          // decoded scans from the LMS
  kScansDroppedQueueFull,  // scans the fit could not keep up with
  kModelsTruncated,        // more polylines than a LocalModel holds
  kLaserReconnects,
  kBaseCommandTimeouts,    // the motion watchdog stopped the base
  kBaseCommandsRefused,    // motion commands the base controller refused
  kTimerTicksMissed,       // the loop woke too late to see a timer tick
  kOverrunProtectiveField, // overruns of the protective field's task (appended after the others)
  kProtectiveStops,        // times the protective stop engaged
  kProtectiveRefusals,     // motion commands refused while stopped: their first segment was not clear
  kCount,
};
static_assert(static_cast<std::size_t>(StatusCounter::kCount) <= kMaxStatusCounters);

struct Status {
  double stamp_s = 0.0;
  core::Pose2 odometry;
  double speed_m_s = 0.0;
  double turn_rate_rad_s = 0.0;
  RobotState state = RobotState::kIdle;
  std::uint32_t faults = 0;
  std::uint8_t counter_count = 0;
  std::array<std::uint64_t, kMaxStatusCounters> counters{};

  void set(StatusCounter c, std::uint64_t v) noexcept;
  [[nodiscard]] std::uint64_t get(StatusCounter c) const noexcept;
};

EncodeResult encode_status(const Status& status, std::span<std::uint8_t> out) noexcept;
CodecStatus decode_status(std::span<const std::uint8_t> in, Status& status) noexcept;

}  // namespace nbvscout::link
