// The waypoints of a link::Command as the base's path: the wire's
// waypoints (odometry frame, metres, with each segment's speed) as
// base::Waypoint, for the path
// follower and for the protective stop's release test. A command of any
// other kind has none. Used by the onboard loop and by the exploration
// benchmark's simulated robot, which runs the same onboard logic.
//
// Memory: the caller's CommandPath (link::kMaxWaypoints waypoints); no
// allocation, no exceptions. Complexity: O(waypoints).
#pragma once

#include <algorithm>
#include <array>
#include <cstddef>
#include <span>

#include "offboard_link/command.hpp"
#include "onboard/base/path_follower.hpp"

namespace nbvscout::app {

using CommandPath = std::array<base::Waypoint, link::kMaxWaypoints>;

// The path of `c` written into `out`; empty unless `c` is a waypoint path.
[[nodiscard]] inline std::span<const base::Waypoint> command_path(const link::Command& c, CommandPath& out) noexcept {
  if (c.kind != link::CommandKind::kWaypointPath) return {};
  const std::size_t n = std::min<std::size_t>(c.waypoint_count, out.size());
  for (std::size_t i = 0; i < n; ++i) out[i] = base::Waypoint{c.waypoints[i].x_m, c.waypoints[i].y_m, c.waypoints[i].speed_m_s};
  return {out.data(), n};
}

}  // namespace nbvscout::app
