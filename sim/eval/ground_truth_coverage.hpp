// GroundTruthCoverage: the coverage figure of an exploration run, "the
// fraction of the ground-truth free area, reachable from the start, that
// lies inside F" (world::ReachableArea), for a layout model the NBV process
// wrote. The layout is in the odometry frame, whose origin is the robot's
// power-on pose in the floor plan: each ring of F is moved by that pose
// into the plan's frame and the area inside it measured against the
// ground truth.
//
// Evaluation code, outside production: the NBV process knows no floor
// plan, so it writes its layout (per view and at the end) and this class,
// nbvscout-eval and the tests compute the figure from it. Allocates; load
// O(V log V) in the plan's vertices, of() O((V + W) log(V + W)) with W the
// layout's vertices.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <utility>

#include "offboard/layout/layout_model.hpp"
#include "sim/world/reachable_area.hpp"

namespace nbvscout::eval {

class GroundTruthCoverage {
 public:
  // The floor plan `map` (the simulator's map formats, world.yaml's default
  // map settings), the robot's power-on pose in it and the robot's radius
  // (the planner's). nullopt with `error` set when the plan does not load or
  // the robot does not fit at the start.
  [[nodiscard]] static std::optional<GroundTruthCoverage> load(const std::filesystem::path& map, core::Pose2 start,
                                                               double robot_radius_m, std::string& error);

  // The coverage of `model`'s free region, in [0, 1].
  [[nodiscard]] double of(const layout::LayoutModel& model) const;

 private:
  GroundTruthCoverage(world::ReachableArea truth, core::Pose2 start) : truth_(std::move(truth)), start_(start) {}

  world::ReachableArea truth_;
  core::Pose2 start_;
};

}  // namespace nbvscout::eval
