// MonitorView: what the navigation monitor shows besides the layout model
// itself: the robot, its trail, the planner's candidates and choice, the
// exploration's figures and the session's phase. The NBV session fills one
// and hands it to MonitorHub::publish with the model; every position is in
// the layout's world frame (REP-103, metres, radians counter-clockwise).
//
// Memory: O(trail + sensing + path + candidates + closed edges + loop closures + scan). A plain aggregate.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "core/pose2.hpp"
#include "core/vec2.hpp"

namespace nbvscout::monitor {

// One sampled NBV candidate with its scores (gain: the estimated new area
// it would see, m^2; goodness: gain discounted by the path to it, the
// planner's ranking value).
struct ScoredCandidate {
  double x = 0.0;
  double y = 0.0;
  double gain = 0.0;
  double goodness = 0.0;
};

// A free edge over the termination threshold that the planner closed as
// unobservable (nbv::FreeEdgeCloser), with its reason: "grazing" or
// "out-of-reach".
struct ClosedFreeEdge {
  core::Vec2 a;
  core::Vec2 b;
  std::string reason;
};

// A loop closure of the pose graph: the sensor positions of the two views
// whose alignment it is (layout::ViewGraph), at their optimised poses.
struct LoopClosure {
  core::Vec2 a;
  core::Vec2 b;
};

struct MonitorView {
  core::Pose2 robot;                          // latest robot pose
  std::vector<core::Vec2> trail;              // robot positions so far
  std::vector<core::Vec2> sensing_positions;  // where the 360 deg views were taken
  std::vector<core::Vec2> planned_path;       // current planned path, robot to goal
  std::optional<core::Vec2> goal;             // chosen next sensing position
  std::vector<ScoredCandidate> candidates;
  std::size_t views = 0;                        // sensing operations merged
  double path_m = 0.0;                          // path length driven so far
  std::size_t free_edges_left = 0;              // free edges longer than the termination threshold
  double longest_free_edge_m = 0.0;
  std::vector<ClosedFreeEdge> closed_edges;     // of those, the ones no reachable position observes
  std::vector<LoopClosure> loop_closures;       // the pose graph's loop-closure edges
  std::size_t optimisations = 0;                // pose graph optimisations so far
  double graph_shift_m = 0.0;                   // the farthest the latest one moved a view
  // One of: waiting-for-robot, sensing, planning, driving, paused, complete, stopped.
  std::string phase = "waiting-for-robot";
  bool paused = false;
  bool continuous = false;                      // laser in continuous mode
  bool robot_connected = false;
  bool protective_stop = false;                 // the robot's onboard protective stop holds the base
  std::uint64_t protective_stops = 0;           // times it engaged (the robot's Status counter)
  std::string message;                          // last event worth a line in the status bar
  // Latest continuous-mode scan as polylines in the world frame (none: empty).
  std::vector<std::vector<core::Vec2>> scan;
};

}  // namespace nbvscout::monitor
