// A 360 deg view at one sensing position from four scans taken 90 deg
// apart, the paper's artifice for a 180 deg sensor (its Figure 7): the first
// local model is merged at its nominal heading, and each next one is aligned
// with what is merged so far, its prior being the nominal heading (the
// alignment absorbs the small errors of turning in place), then merged.
//
// Memory: one LayoutModel. Complexity: three alignments and four merges.
#pragma once

#include <array>
#include <span>

#include "offboard/layout/layout_builder.hpp"
#include "offboard/layout/layout_model.hpp"
#include "offboard/layout/layout_params.hpp"
#include "offboard/layout/local_model.hpp"

namespace nbvscout::layout {

struct View360 {
  LayoutModel model;
  std::array<StepReport, 4> steps;  // steps[k].alignment.pose: the estimated pose of view k
};

// `headings_rad[k]` is the nominal heading of view k at `position` (world frame).
[[nodiscard]] View360 merge_four_views(std::span<const LocalModel, 4> views, std::span<const double, 4> headings_rad,
                                       Vec2 position, const LayoutParams& params);

}  // namespace nbvscout::layout
