// ViewEstimator: what a 360 deg view from a candidate position q would
// bring, by the paper's ray-cast estimates on the current safe region F
// (Gonzalez-Banos et al. 1999, section 4):
//   * new space: `rays` equally spaced rays from q; on each, the segment
//     between r and R is cut at the first solid edge of F and the length of
//     its parts outside F is added up (metres), and so is the area of the
//     ray's sector (width 2 pi / rays) over those parts, dtheta / 2 *
//     (t1^2 - t0^2): the unexplored area q may see through F's free edges,
//     which is what coverage counts (far space weighs more than near);
//     With the merged views' polylines (below), each ray is also cut at
//     the first of them it meets, on either side and at any incidence: a
//     wall the robot has already fitted hides what lies behind it, so a
//     free edge left along a wall seen too obliquely to be solid (a sliver
//     between F and that wall) promises no new space behind the wall. Each
//     polyline segment grows by half a gap threshold at both ends: where
//     walls meet at a corner their fitted ends fall a few centimetres short
//     of it, and a ray through that crack would count the whole sector out
//     to R outside the building;
//   * overlap: the length of known walls seen from q, estimated from the
//     same rays: a ray whose first wall hit lies in [r, overlap range], on
//     the wall's front side, at incidence <= eta, adds the wall length it
//     stands for, d * dtheta / cos(incidence). Alignment at q needs this to
//     exceed a threshold. The walls are the merged views' polylines when the
//     caller gives them, since those are what ModelAligner matches, and the
//     robot fits them to the laser's physical range: the overlap range is
//     that range (candidates.overlap_range_m, at least R), so a position in
//     a room wider than 2R, whose walls F has not reached, still counts the
//     walls its laser will see. Without them, F's solid edges within R.
// A free edge no longer than a gap threshold (the termination test's)
// blocks rays like a solid edge: the run ends with such edges open, so what
// lies behind them is no gain. They are the slits the layout leaves between
// walls seen from both sides (counting the space behind them made the robot
// circle around them), and the corners that views cut short, through which
// a single ray could reach R outside the building and weigh more than the
// rest of a late view. So does a free edge closed as unobservable
// (FreeEdgeCloser): what lies behind it will not be sensed.
// F's edges (metres, free space on their left, labelled solid or free) sit
// in a uniform grid (layout::SegmentGrid); each ray walks the cells it passes through
// and stops after the cell holding its first solid (or closed) hit.
//
// Memory: O(E + W) for E edges of F and W wall segments, plus a crossing
// buffer reused between calls. Complexity: build O(E + W); evaluate
// O(rays * (cells to the first hit + edges in them) * log), twice with walls.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "core/vec2.hpp"
#include "offboard/layout/safe_region.hpp"
#include "offboard/nbv/grid_options.hpp"
#include "offboard/nbv/planner_params.hpp"

namespace nbvscout::nbv {

struct ViewEstimate {
  double new_space_m = 0.0;   // sum over rays of their length outside F
  double new_area_m2 = 0.0;   // sum over rays of their sector's area outside F (dtheta / 2 * (t1^2 - t0^2))
  double overlap_m = 0.0;    // solid edge length visible under r, R, eta
};

class ViewEstimator {
 public:
  // Free edges no longer than `min_gap_m` count as solid for the new-space
  // estimate (not for the overlap). Walls count for
  // the overlap up to max(R, overlap_range_m); each grows by wall_gap_m / 2
  // at both ends, so that gaps between walls narrower than wall_gap_m block.
  ViewEstimator(const PlannerSensing& sensing, std::size_t rays, double min_gap_m = 0.0, double overlap_range_m = 0.0,
                double wall_gap_m = 0.0);

  // `closed`: empty, or one flag per edge of F (rings in order), 1 for a
  // free edge closed as unobservable. `walls`: the merged views' polylines
  // in F's frame (free space on their left), or empty for F's solid edges.
  void build(const layout::SafeRegion& region, std::span<const std::uint8_t> closed = {},
             std::span<const layout::ModelSegment> walls = {});
  [[nodiscard]] ViewEstimate evaluate(core::Vec2 q);
  [[nodiscard]] std::size_t edges() const noexcept { return a_.size(); }

 private:
  struct Crossing {
    double t = 0.0;
    std::size_t edge = 0;
  };

  // Along direction d from q: the first wall hit within the overlap range
  // (infinity if none), and the overlap it stands for, if it counts.
  struct WallHit {
    double t = 0.0;
    double overlap_m = 0.0;
  };
  [[nodiscard]] WallHit first_wall(core::Vec2 q, core::Vec2 d, double dtheta);

  PlannerSensing sensing_;
  std::size_t rays_;
  double min_gap_m_;
  double overlap_range_m_;
  double wall_gap_m_;
  double cos_eta_;
  std::vector<core::Vec2> a_;
  std::vector<core::Vec2> b_;
  std::vector<bool> solid_;
  std::vector<bool> opaque_;  // solid, closed, or a free edge no longer than min_gap_m
  layout::SegmentGrid grid_{kGridOptions};
  std::vector<Crossing> crossings_;
  std::vector<core::Vec2> wall_a_;
  std::vector<core::Vec2> wall_b_;
  layout::SegmentGrid wall_grid_{kGridOptions};
};

}  // namespace nbvscout::nbv
