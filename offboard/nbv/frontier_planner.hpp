// FrontierPlanner: the two baselines bench-explore runs against the NBV
// planner, on the same layout F and the same shortest paths:
//   * nearest-frontier (Yamauchi 1997): go to the frontier whose goal is
//     nearest along the path through shrunk F;
//   * explore-lite (m-explore's explore_lite): go to the frontier of least
//     cost potential_scale * d - gain_scale * size, with d the straight-line
//     distance from the robot to the frontier's nearest point and size its
//     length (both metres, as explore_lite's cells times the resolution).
// A frontier is a maximal chain of consecutive free edges of one ring of F
// longer than min_length_m; its goal is the point of the goal region (F
// shrunk by radius + clearance) nearest the chain's midpoint by length, or,
// when that is unreachable or blacklisted, nearest one of six more points
// spread along the chain on either side. A
// goal within blacklist_radius_m of a past sensing position is skipped (as
// explore_lite blacklists frontiers it could not make progress on), so the
// robot never senses twice from the same place. Termination is the same
// test as the NBV planner's.
//
// Memory: the graph (see FreeSpaceGraph) plus O(E) for the frontiers.
// Complexity per plan: the graph build, O(E) to find frontiers, and one
// nearest-goal and one distance query per point tried (at most 7 per frontier).
#pragma once

#include <cstdint>
#include <span>

#include "offboard/layout/safe_region.hpp"
#include "offboard/nbv/free_space_graph.hpp"
#include "offboard/nbv/plan.hpp"
#include "offboard/nbv/planner_params.hpp"

namespace nbvscout::nbv {

enum class FrontierStrategy : std::uint8_t { kNearest, kExploreLite };

class FrontierPlanner {
 public:
  // `params` must have passed validate().
  FrontierPlanner(const PlannerParams& params, FrontierStrategy strategy);

  Plan plan(const layout::SafeRegion& region, core::Vec2 position, std::span<const core::Vec2> visited);

 private:
  PlannerParams params_;
  FrontierStrategy strategy_;
  FreeSpaceGraph graph_;
};

}  // namespace nbvscout::nbv
