// TransientDetector: solid edges of the layout that a new local model sees
// through. Before F and f are merged, P's solid edges near f are clipped (as
// open paths, Clipper's line clipping) against f shrunk by transient_margin
// (ClipperOffset): what remains lies well inside space the new view saw
// free, so the surface that was there has moved (a person, a door, a cart).
// Pieces of at least transient_min_length are reported; the union then
// removes them from the layout by itself. The margin keeps alignment and
// range noise from flagging walls that f merely touches.
//
// Memory: O(n + m) for the local region and the solid edges near it.
// Complexity: O((n + m) log(n + m)) (the offset and the clip).
#pragma once

#include <cstdint>
#include <vector>

#include "offboard/layout/labelled_ring.hpp"
#include "offboard/layout/layout_params.hpp"
#include "offboard/layout/safe_region.hpp"

namespace nbvscout::layout {

struct TransientObject {
  std::vector<core::Vec2> polyline;  // world frame, metres
  std::uint32_t step = 0;      // the merge step that saw through it
};

class TransientDetector {
 public:
  explicit TransientDetector(const MergeParams& params) noexcept : params_(params) {}

  // Appends what `f` (world frame) sees through in `region` to `out`.
  void detect(const SafeRegion& region, const LabelledRing& f, std::uint32_t step,
              std::vector<TransientObject>& out) const;

 private:
  MergeParams params_;
};

}  // namespace nbvscout::layout
