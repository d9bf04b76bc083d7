// LabelledRing: one boundary ring of the layout's safe region in integer
// millimetres (world frame), with a label per edge: labels[i] is the edge
// path[i] -> path[(i + 1) % n]. Outer rings are counter-clockwise and holes
// clockwise, as Clipper returns them, so free space is always on the left.
//
// Memory: O(n) for n vertices. Complexity: O(1) access.
#pragma once

#include <polyclipping/clipper.hpp>

#include <vector>

#include "offboard/layout/local_model.hpp"

namespace nbvscout::layout {

struct LabelledRing {
  ClipperLib::Path path;
  std::vector<EdgeLabel> labels;

  [[nodiscard]] std::size_t size() const noexcept { return path.size(); }
  [[nodiscard]] const ClipperLib::IntPoint& next(std::size_t i) const noexcept {
    return path[i + 1 == path.size() ? 0 : i + 1];
  }
};

}  // namespace nbvscout::layout
