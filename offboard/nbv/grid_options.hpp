// The planner's segment-grid settings: 0.5 m cells, and every edge's box
// grown by 1 mm so that a walk's rounding at a cell corner cannot miss an
// edge (the view estimator's rays and the free-space graph's sight lines
// walk these grids with layout::SegmentGrid::walk). Constants only.
#pragma once

#include "offboard/layout/segment_grid.hpp"

namespace nbvscout::nbv {

inline constexpr layout::SegmentGridOptions kGridOptions{
    .cell_size_m = 0.5, .padding_m = 1e-3, .only_reached_cells = false};

}  // namespace nbvscout::nbv
