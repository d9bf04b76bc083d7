// UserRequest and RequestAnswer: what a person asks the NBV session through
// the monitor's buttons and map clicks, and the session's answer. The HTTP
// side queues a request in MonitorHub; the session thread pops it, decides
// (e.g. refuses a goal outside the safe region) and answers by id.
//
// Memory: a few words and the answer's message. Plain aggregates.
#pragma once

#include <cstdint>
#include <string>

#include "core/vec2.hpp"

namespace nbvscout::monitor {

enum class RequestKind : std::uint8_t {
  kPlanNext,    // ask the NBV planner for the next position
  kGoTo,        // go to `goal` (world frame, metres) and sense there
  kPause,
  kResume,
  kContinuous,  // laser continuous mode on (`on`) or off
};

struct UserRequest {
  std::uint64_t id = 0;
  RequestKind kind = RequestKind::kPlanNext;
  core::Vec2 goal;  // kGoTo only
  bool on = false;    // kContinuous only
};

struct RequestAnswer {
  bool accepted = false;
  std::string message;
};

[[nodiscard]] const char* to_string(RequestKind kind) noexcept;

}  // namespace nbvscout::monitor
