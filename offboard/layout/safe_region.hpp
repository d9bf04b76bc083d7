// SafeRegion: the layout's safe region F, the union of every merged local
// safe region, as labelled rings in integer millimetres (world frame). Its
// solid edges are the layout's polylines P; its free edges are where the
// unexplored space begins.
//
// Besides holding the rings it answers the questions asked of F:
//   * solid_segments(): P as segments in metres, free space on their left,
//     for alignment;
//   * shrunk(): F offset inwards by the robot radius with Clipper's
//     ClipperOffset (the region the robot's centre may reach);
//   * termination(): the paper's test, complete when no free edge is longer
//     than a threshold (0 for the strict test: no free edge at all).
//
// Memory: O(n) for n vertices. Complexity: solid_segments, termination and
// area O(n); shrunk O(n log n) (Clipper).
#pragma once

#include <polyclipping/clipper.hpp>

#include <cstddef>
#include <vector>

#include "core/vec2.hpp"
#include "offboard/layout/labelled_ring.hpp"

namespace nbvscout::layout {

struct ModelSegment {
  core::Vec2 a;
  core::Vec2 b;
  bool a_terminal = false;  // a meets a free edge (an end of a wall in the layout)
  bool b_terminal = false;
  double a_half_gap_m = 0.0;  // the end lies about this far beyond a (see LocalSegment)
  double b_half_gap_m = 0.0;
};

struct TerminationReport {
  bool complete = false;
  std::size_t free_edges = 0;            // all free edges
  std::size_t free_edges_over = 0;       // free edges longer than the threshold
  double longest_free_edge_m = 0.0;
  double free_length_m = 0.0;
  double solid_length_m = 0.0;
};

class SafeRegion {
 public:
  std::vector<LabelledRing> rings;

  [[nodiscard]] bool empty() const noexcept { return rings.empty(); }
  [[nodiscard]] std::size_t edge_count() const noexcept;
  [[nodiscard]] std::size_t solid_edge_count() const noexcept;
  [[nodiscard]] double area_m2() const noexcept;  // outer rings minus holes

  // Appends P's segments of at least min_length_m to `out`.
  void solid_segments(double min_length_m, std::vector<ModelSegment>& out) const;
  [[nodiscard]] ClipperLib::Paths paths() const;
  // F offset inwards by radius_m (mitred corners, limited to 2 radii).
  [[nodiscard]] ClipperLib::Paths shrunk(double radius_m) const;
  [[nodiscard]] TerminationReport termination(double max_free_edge_m) const noexcept;
  // Point inside F (on the boundary counts as inside).
  [[nodiscard]] bool contains(core::Vec2 p) const;
};

}  // namespace nbvscout::layout
