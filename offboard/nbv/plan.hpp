// Plan: what one planning step returns, for the NBV planner and the
// frontier baselines alike: the next sensing position and the waypoint path
// to it through F shrunk by the robot radius, or why there is none.
//
// Memory: O(waypoints). Complexity: plain aggregate.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "core/vec2.hpp"

namespace nbvscout::nbv {

enum class PlanStatus : std::uint8_t {
  kGoal,         // goal and path are set
  kComplete,     // termination: every free edge of F is shorter than the threshold or closed (unobservable)
  kNoCandidate,  // free edges remain, but no reachable sample passes the filters
};

[[nodiscard]] constexpr const char* describe(PlanStatus s) noexcept {
  switch (s) {
    case PlanStatus::kGoal:
      return "goal";
    case PlanStatus::kComplete:
      return "complete";
    case PlanStatus::kNoCandidate:
      return "no-candidate";
  }
  return "unknown";
}

// Why a free edge longer than the termination threshold is closed
// (FreeEdgeCloser): no reachable position can observe it.
enum class ClosedReason : std::uint8_t {
  kGrazing,     // seen from reachable positions only at incidences above eta
  kOutOfReach,  // no reachable position sees it within R
};

[[nodiscard]] constexpr const char* describe(ClosedReason r) noexcept {
  switch (r) {
    case ClosedReason::kGrazing:
      return "grazing";
    case ClosedReason::kOutOfReach:
      return "out-of-reach";
  }
  return "unknown";
}

struct ClosedEdge {
  core::Vec2 a;
  core::Vec2 b;
  ClosedReason reason = ClosedReason::kOutOfReach;
  double best_incidence_rad = 0.0;  // the most head-on reachable sight line (pi / 2 when there is none)
};

struct [[nodiscard]] Plan {
  PlanStatus status = PlanStatus::kNoCandidate;
  core::Vec2 goal;
  std::vector<core::Vec2> path;  // from the start to the goal, in F's frame
  double path_length_m = 0.0;
  double gain_m = 0.0;             // new-space estimate at the goal (nbv) or frontier size (baselines)
  double gain_m2 = 0.0;            // new-area estimate at the goal (nbv only)
  double score = 0.0;              // goodness (nbv) or minus cost (baselines)
  std::size_t samples = 0;         // candidates drawn
  std::size_t kept = 0;            // candidates past the overlap and gain filters
  std::vector<ClosedEdge> closed;  // free edges over the threshold that no reachable position observes (nbv only)
};

}  // namespace nbvscout::nbv
