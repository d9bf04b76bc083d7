// RegionMerger: F' = F union f with Clipper (integer millimetres), then the
// labels of F' and the fusion of its edges.
//
// Clipper keeps no attributes on edges, so every edge of the union is
// labelled afterwards from the inputs it came from: an output edge either
// is an input edge (looked up exactly in a hash of directed input edges) or
// lies along input edges (split at an intersection, or where the two
// inputs' boundaries coincide; found through a SegmentGrid of the input
// edges near f, collinear within kLabelToleranceMm and with the same
// direction). Where solid input edges run along it, it is solid, and it is
// split where that changes; an edge found on no input (rounding) is free,
// the conservative label, and counted.
// Collinear input vertices are preserved during the union so that a solid
// and a free edge never come out as one; EdgeFuser then fuses same-label
// runs. Outer rings and holes both keep free space on their left, and the
// union uses the Positive fill rule, so rings that fusion left slightly
// self-intersecting are repaired by the next merge.
//
// Memory: the union's output and two indexes of the input edges, O(N + n)
// for a model of N and a local region of n vertices. Complexity:
// O((N + n) log(N + n)) for the union (Vatti sweep), O(N + n) expected for
// labelling and fusion.
#pragma once

#include <polyclipping/clipper.hpp>

#include <cstddef>
#include <cstdint>
#include <unordered_map>
#include <utility>
#include <vector>

#include "offboard/layout/edge_fuser.hpp"
#include "offboard/layout/labelled_ring.hpp"
#include "offboard/layout/layout_params.hpp"
#include "offboard/layout/safe_region.hpp"
#include "offboard/layout/segment_grid.hpp"

namespace nbvscout::layout {

struct MergeStats {
  std::size_t output_edges = 0;
  std::size_t split_edges = 0;        // labelled by the geometric lookup
  std::size_t unlabelled_edges = 0;   // found on no input edge: labelled free
  std::size_t fused_vertices = 0;     // removed by edge fusion
  std::size_t dropped_rings = 0;      // below min_ring_area_m2
};

class RegionMerger {
 public:
  static constexpr double kLabelToleranceMm = 2.0;
  static constexpr double kMinPieceMm = 10.0;

  explicit RegionMerger(const MergeParams& params);

  // region := region union f. `f` is in the world frame, counter-clockwise.
  MergeStats merge(SafeRegion& region, const LabelledRing& f);

 private:
  struct Edge {
    ClipperLib::IntPoint a;
    ClipperLib::IntPoint b;
    EdgeLabel label;
  };
  struct KeyHash {
    std::size_t operator()(const std::uint64_t& k) const noexcept { return static_cast<std::size_t>(k); }
  };

  void index_inputs(const SafeRegion& region, const LabelledRing& f);
  // The labelled pieces of output edge a-b into pieces_ (a first).
  void label_edge(const ClipperLib::IntPoint& a, const ClipperLib::IntPoint& b, MergeStats& stats);
  // Length of input edges collinear with a-b along it; their solid spans into spans_.
  double coverage(core::Vec2 a, core::Vec2 b);
  [[nodiscard]] bool near_f(const ClipperLib::IntPoint& a, const ClipperLib::IntPoint& b) const;

  MergeParams params_;
  EdgeFuser fuser_;
  std::unordered_map<std::uint64_t, std::uint32_t, KeyHash> exact_;  // hash of (a, b) -> first edge index
  std::vector<std::uint32_t> chain_;  // next edge with the same hash
  std::vector<Edge> edges_;           // every input edge
  std::vector<std::uint32_t> near_;   // input edges near f, indexed by near_grid_
  std::vector<core::Vec2> near_a_;
  std::vector<core::Vec2> near_b_;
  SegmentGrid near_grid_;
  ClipperLib::cInt f_x0_ = 0;
  ClipperLib::cInt f_y0_ = 0;
  ClipperLib::cInt f_x1_ = 0;
  ClipperLib::cInt f_y1_ = 0;
  std::vector<std::pair<double, double>> spans_;
  std::vector<std::pair<ClipperLib::IntPoint, EdgeLabel>> pieces_;
};

}  // namespace nbvscout::layout
