// LayoutModel: the whole model M = (P, F) plus what the paper keeps beside
// it: the safe region F (whose solid edges are the layout's walls), the
// small-object map, the transient objects, and the robot's path with its
// sensing positions.
// World frame: the odometry frame at the first sensing position (the first
// local model is merged at its odometry pose), metres and radians.
//
// The polylines of every merged local model are kept too (views): P is
// their set, of which F's solid edges are the parts seen within the sensing
// limits that the union left outermost. Alignment matches against the
// views themselves (see LayoutBuilder).
//
// Memory: O(size of F + views + objects + path). It is a plain aggregate.
#pragma once

#include <cstdint>
#include <vector>

#include "core/pose2.hpp"
#include "offboard/layout/local_model.hpp"
#include "offboard/layout/safe_region.hpp"
#include "offboard/layout/small_object_map.hpp"
#include "offboard/layout/transient_detector.hpp"

namespace nbvscout::layout {

struct SensingPosition {
  core::Pose2 pose;
  double stamp_s = 0.0;
  bool merged = false;    // its local model is part of F
  bool reliable = false;  // its alignment passed (the first position is reliable by definition)
};

// The polylines p of one merged local model, kept in its sensor frame with
// the pose it was merged at: the segments alignment matches new views with.
struct MergedView {
  std::uint32_t step = 0;
  core::Pose2 pose;
  std::vector<LocalSegment> segments;

  // Appends its segments (small objects left out) carried into the world by `pose`.
  void append_world_segments(std::vector<ModelSegment>& out) const {
    for (const LocalSegment& s : segments) {
      if (s.small_object) continue;
      out.push_back(ModelSegment{pose.apply(s.a), pose.apply(s.b), s.a_real_end, s.b_real_end, s.a_half_gap_m,
                                 s.b_half_gap_m});
    }
  }
};

struct LayoutModel {
  SafeRegion region;
  std::vector<MergedView> views;
  SmallObjectMap small_objects;
  std::vector<TransientObject> transients;
  std::vector<SensingPosition> path;
};

}  // namespace nbvscout::layout
