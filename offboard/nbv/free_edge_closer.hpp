// FreeEdgeCloser: the free edges of the safe region F that no safe position
// can observe, decided geometrically from the sensing model (r, R, eta) and
// the places the robot can reach, so that exploration ends when what is left
// open cannot be sensed (issue 16: a building's run must reach `complete`).
// A free edge e (free space of F on its left) is observable when some point
// q that the robot's centre can reach (FreeSpaceGraph's goal region, in the
// component of the robot's position) sees a point p of e along a sight line
// inside F (crossing no edge of F), at a range in [r, R], with the line
// within eta of e's normal. The incidence test stands for the surface that
// will be sensed behind e: a free edge is where a view stopped, most often
// along a wall seen too obliquely, so the wall lies about parallel to e and
// is met at about the same incidence. Otherwise e is closed, with a reason:
//   * grazing: reachable positions see e, but only at incidences above eta
//     (a sliver along a wall seen at a grazing angle; the best is reported);
//   * out of reach: no reachable position sees e within R (a gap narrower
//     than the robot, or space reached only through another closed edge);
//   * wall behind: e is in a chain of consecutive free edges between two
//     solid edges, and behind every edge of the chain (the short ones too)
//     a wall polyline that some view fitted (at any incidence, so also one
//     too oblique to be solid), facing F (the sensor that fitted it on the
//     same side: a polyline runs in increasing bearing, its sensor on its
//     left, as F lies on a free edge's left; the far face of a thin wall,
//     seen from the next room, does not count), lies within wall_behind_m
//     along the edge's outward normal at every probe. The unknown behind the chain is then
//     a strip, closed at both ends by solid edges, thinner than the band
//     the robot's centre keeps from walls (the planner passes robot radius
//     + clearance): the robot never enters it, and sensing it again could
//     only move F's boundary within that band onto a wall already in the
//     layout. This is the sliver that views along a corridor leave where
//     they saw its walls beyond eta; without it a building's run spends its
//     last views on them one by one (issue 16). A chain that leaves the
//     wall anywhere (the occlusion edge of a wedge into a room running
//     along a wall, then back) stays open. Checked first: no search.
// When the robot's position could not be moved into the walls' region
// (FreeSpaceGraph::start_usable: after an alignment error or a protective
// stop against a wall), nothing is reachable and every edge would close as
// out of reach, ending the run `complete` with rooms unexplored: then no
// edge is closed by the search, and the planner says it has no candidate.
// The search runs from e: probes along e every `probe_step_m`, sight lines
// from each probe into F at every `direction_step_rad` within 90 deg of the
// normal (most head-on first), each cut at the first edge of F it meets and
// at R, and walked at the raster's cell size for a point of the goal region
// (RegionRaster, O(1) each). A component of the goal region is reached
// when it holds a node of the graph that Dijkstra reached from the robot
// (the start, moved off a wall if it was too near one, and the reflex
// vertices), or, when the caller gives them, a place the robot sensed from
// (a passage F lost since does not put what the robot saw from there out
// of reach: NbvPlanner asks this before it calls a run complete). A
// component without either is asked of the exact graph at the
// points found in it strictly inside the goal region: reached at the first
// finite path length, not reached after kMissesToDecide points without one
// (a point may be seen by no node although its component is reached). The
// decision is remade at every plan, so an edge that more of F makes
// observable opens again.
//
// Memory: O(E + W) for F's E edges and W walls (their grids and flags)
// plus the raster of the goal region (one byte per cell). Complexity per
// decide(): O(E + W) to index, the raster build (see RegionRaster), and per
// free edge longer than the threshold: probes short wall walks, then
// probes * directions ray walks (cells crossed + edges in
// them) plus R / cell raster tests each, and at most kMissesToDecide
// distance_to queries per component of the goal region without a node.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "core/vec2.hpp"
#include "offboard/layout/safe_region.hpp"
#include "offboard/layout/segment_grid.hpp"
#include "offboard/nbv/free_space_graph.hpp"
#include "offboard/nbv/plan.hpp"
#include "offboard/nbv/planner_params.hpp"
#include "offboard/nbv/region_raster.hpp"

namespace nbvscout::nbv {

struct CloserParams {
  double min_length_m = 0.5;         // free edges no longer than this are the termination test's, not decided here
  double probe_step_m = 0.1;         // probes along an edge
  double direction_step_rad = 0.0872664625997165;  // 5 deg between sight lines from a probe
  double cell_m = 0.05;              // raster of the reachable goal region
  double wall_behind_m = 0.0;        // a seen wall this near behind every probe closes the edge; 0: never
};

class FreeEdgeCloser {
 public:
  static constexpr std::uint8_t kMissesToDecide = 8;

  FreeEdgeCloser(const PlannerSensing& sensing, const CloserParams& params);

  // Decides every free edge of `region` longer than min_length_m; `graph`
  // must have been built on `region` from the robot's position. `walls`:
  // the layout's fitted polylines in F's frame (LayoutModel's views), for
  // the wall-behind test; empty: no edge closes for that reason.
  // `visited`: where the robot has sensed from (F's frame). A component of
  // the goal region that holds one is reachable, whatever the graph says:
  // the robot stood there, and a passage F lost since (views moved by the
  // pose graph, a misaligned view) does not make what it sees out of reach.
  void decide(const layout::SafeRegion& region, FreeSpaceGraph& graph,
              std::span<const layout::ModelSegment> walls = {}, std::span<const core::Vec2> visited = {});

  // One flag per edge of F, rings in order: 1 for a closed free edge.
  [[nodiscard]] std::span<const std::uint8_t> closed_flags() const noexcept { return closed_; }
  [[nodiscard]] const std::vector<ClosedEdge>& closed_edges() const noexcept { return closed_edges_; }
  // Free edges longer than min_length_m that some reachable position observes.
  [[nodiscard]] std::size_t open_count() const noexcept { return open_; }
  // After decide(): the goal region's component that holds q is reached (a
  // node the robot's paths reach, or a place given as visited, lies in it).
  // False outside the goal region, for a component the decision left open,
  // and from an unusable start. O(1).
  [[nodiscard]] bool reached(core::Vec2 q) const noexcept;

 private:
  // The best cosine of incidence of a confirmed sight line onto edge i; -1 if none.
  [[nodiscard]] double best_view(std::size_t i, FreeSpaceGraph& graph);
  // A wall lies behind every probe of edge i within wall_behind_m.
  [[nodiscard]] bool wall_behind(std::size_t i);

  PlannerSensing sensing_;
  CloserParams params_;
  double cos_eta_;
  std::vector<core::Vec2> a_;
  std::vector<core::Vec2> b_;
  std::vector<std::uint8_t> closed_;
  layout::SegmentGrid grid_;
  std::vector<core::Vec2> wall_a_;  // the walls of the wall-behind test
  std::vector<core::Vec2> wall_b_;
  layout::SegmentGrid wall_grid_;
  RegionRaster raster_;
  std::vector<std::int8_t> component_reached_;  // per raster component: -1 undecided, 0 no, 1 yes
  std::vector<std::uint8_t> component_misses_;  // points strictly inside it that no reached node sees
  std::vector<double> directions_;  // offsets from the normal, most head-on first
  std::vector<ClosedEdge> closed_edges_;
  std::size_t open_ = 0;
};

}  // namespace nbvscout::nbv
