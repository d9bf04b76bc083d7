// The local safe region f carried into the world frame by a pose and rounded
// to integer millimetres, as the labelled ring RegionMerger takes. Vertices
// that rounding makes coincide are dropped; the edge that survives keeps
// its own label.
//
// Memory: O(n) for n vertices. Complexity: O(n).
#pragma once

#include "core/pose2.hpp"
#include "offboard/layout/labelled_ring.hpp"
#include "offboard/layout/local_model.hpp"

namespace nbvscout::layout {

[[nodiscard]] LabelledRing to_world_ring(const LocalModel& local, const core::Pose2& pose);

}  // namespace nbvscout::layout
