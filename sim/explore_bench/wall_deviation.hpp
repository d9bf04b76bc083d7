// WallDeviation: how far the layout's walls lie from the true walls. Every
// solid edge of the final model's safe region F (integer millimetres, the
// layout frame = the robot's odometry frame at power-on) is moved into the
// map frame by the robot's start pose and sampled every `step_m` (both ends
// included); each sample's distance to the nearest wall segment of the
// floor plan (sim/world FloorPlan, the very geometry the simulated laser
// casts on) is measured by brute force over the walls. The result: the
// largest distance and where it is, the number of samples, the solid length,
// and how much of it lies beyond a tolerance.
//
// Benchmark and test tooling (nbvscout-bench-explore, the e2e tests). Memory: O(1) beyond the inputs. Complexity: O(S * W) for S
// samples and W wall segments (a few hundred each on the test maps).
#pragma once

#include <cstddef>

#include "offboard/layout/layout_model.hpp"
#include "sim/world/floor_plan.hpp"

namespace nbvscout::explore_bench {

struct WallDeviationResult {
  double max_m = 0.0;          // largest sample-to-wall distance
  core::Vec2 worst;           // that sample, map frame
  std::size_t samples = 0;
  double solid_length_m = 0.0;
  double beyond_m = 0.0;       // solid length whose samples lie beyond the tolerance
};

class WallDeviation {
 public:
  WallDeviation(const world::FloorPlan& plan, core::Pose2 start, double step_m)
      : plan_(plan), start_(start), step_m_(step_m) {}

  [[nodiscard]] WallDeviationResult measure(const layout::LayoutModel& model, double tolerance_m) const;
  // Distance from a map-frame point to the nearest wall. O(W).
  [[nodiscard]] double distance_to_walls(core::Vec2 p) const;

 private:
  const world::FloorPlan& plan_;
  core::Pose2 start_;
  double step_m_;
};

}  // namespace nbvscout::explore_bench
