// LayoutModel: the whole model M = (P, F) plus what the paper keeps beside
// it: the safe region F (whose solid edges are P), the small-object map,
// the transient objects, and the robot's path with its sensing positions.
// World frame: the odometry frame at the first sensing position (the first
// local model is merged at its odometry pose), metres and radians.
//
// Memory: O(size of F + objects + path). It is a plain aggregate.
#pragma once

#include <vector>

#include "offboard/layout/pose2.hpp"
#include "offboard/layout/safe_region.hpp"
#include "offboard/layout/small_object_map.hpp"
#include "offboard/layout/transient_detector.hpp"

namespace nbvscout::layout {

struct SensingPosition {
  Pose2 pose;
  double stamp_s = 0.0;
  bool merged = false;    // its local model is part of F
  bool reliable = false;  // its alignment passed (the first position is reliable by definition)
};

struct LayoutModel {
  SafeRegion region;
  SmallObjectMap small_objects;
  std::vector<TransientObject> transients;
  std::vector<SensingPosition> path;
};

}  // namespace nbvscout::layout
