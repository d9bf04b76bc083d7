// EdgeFuser: fusion of consecutive, nearly collinear edges of one label
// (solid with solid, free with free) into one edge, as the paper does after
// each merge to stop edge fragmentation.
//
// Greedy run extension: from an anchor vertex the run grows edge by edge
// while it keeps one label and every vertex it would drop lies within the
// label's tolerance of the chord from the anchor to the run's end; the last
// end that passed becomes the next anchor. A ring starts at a label change
// (or, with one label throughout, at its sharpest corner) so no run wraps
// past its start. Every dropped vertex is within tolerance of the new edge,
// so the region changes by slivers no wider than the tolerance.
//
// Memory: one scratch vector of the ring's size. Complexity: O(n * k) for a
// ring of n vertices and runs of at most k (capped at kMaxRun) vertices.
#pragma once

#include <cstddef>
#include <vector>

#include "offboard/layout/labelled_ring.hpp"

namespace nbvscout::layout {

class EdgeFuser {
 public:
  static constexpr std::size_t kMaxRun = 256;

  EdgeFuser(double solid_tolerance_m, double free_tolerance_m) noexcept;

  // Fuses in place; returns the number of vertices removed.
  std::size_t fuse(LabelledRing& ring);

 private:
  double solid_tol_mm_;
  double free_tol_mm_;
  LabelledRing scratch_;
};

}  // namespace nbvscout::layout
