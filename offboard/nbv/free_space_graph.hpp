// FreeSpaceGraph: where the robot's centre may go in the layout's safe
// region F, and the shortest paths there.
//   * Walls: F shrunk by the robot radius plus half the clearance
//     (SafeRegion::shrunk, Clipper's offset in integer mm); the half
//     clearance absorbs the layout's fitting and alignment errors. Where
//     misaligned views let F leak through a thin wall, a solid edge lies
//     inside F rather than on its boundary, or no edge is left there at all
//     (the two rooms' f overlap across the wall, and the union drops both
//     faces): those parts of F's solid chains and of the views' fitted
//     polylines (Clipper's open-path intersection with F shrunk by 1 cm) get
//     a band of the same width cut out (Clipper's open-path offset), so that
//     the robot still keeps off every wall it has seen, and no path or goal
//     lies through one. A straight move is safe when it crosses no edge of
//     this region.
//   * Nodes: the walls' region shrunk by the other half clearance (eroding
//     by a then b is eroding by a + b), simplified (Clipper's CleanPolygons
//     to simplify_m). Candidate goals are drawn in it, and its reflex
//     vertices are the nodes of a visibility graph (a shortest path among
//     polygonal obstacles bends only at reflex vertices, along lines that
//     keep both of the vertex's neighbours on one side, so only such
//     tangent pairs are tested for visibility); as nodes lie strictly
//     inside the walls' region, "no wall edge crossed" is exact.
//   * Anchors: places the robot's disc is known to have stood (where it
//     sensed from, and places on its drives: ExplorationSession). A doorway F fitted a little narrower than it is (jamb
//     polylines, small objects, alignment error) pinches the goal region
//     shut though the robot stood in it. So a place within
//     2 (robot radius + clearance) of two or more of the goal region's
//     outer rings is a node, joined to the nearest point of each such ring that a
//     straight move crossing no solid edge of F, through F, reaches; those
//     points are nodes too, seen from the graph's other nodes. A passage the
//     robot sensed from stays a passage. Without this the rooms behind such
//     a door were out of reach, and the run ended `complete` with them
//     unexplored (Figure 9's sensor, from a doorway).
//   * Paths: Dijkstra over the visibility graph from the start (with the
//     start as a node, joined to every node it sees, tangent or not). A
//     start that is not strictly inside the goal region first moves
//     straight to the nearest point of the goal region's boundary whose
//     move crosses no solid edge of F: beyond the walls' region after an
//     alignment error, or within the clearance band, where a goal reached
//     within the arrival tolerance can leave the robot (from there the
//     nearest vertices are seen only along lines into the band, and from
//     its outer boundary, to rounding, no line clears the walls' region).
//     When there is no such move, nothing is reachable from outside the
//     walls' region, and a start inside it stays where it is. The
//     distance to any point q is then min over nodes v seeing q of
//     dist(v) + |v q|: nodes are tried in increasing dist(v) + |v q| and
//     the first that sees q is the answer. path_to(q) returns the waypoints.
// Wall edges and F's solid edges sit in uniform grids (layout::SegmentGrid), so a sight
// test walks only the cells along the segment and stops at the first wall.
//
// Memory: O(V + T) for V graph nodes and T tangent visible pairs, plus
// O(E) edges. Complexity: build O(E log E) for the Clipper offsets and
// clips, plus O(V^2) tangent tests and a sight test (O(cells along it +
// edges in them)) per tangent pair, plus for A anchors a grid of the goal
// region's edges (O(E)) and, per anchor, distance tests to the edges in the
// cells within reach, a point-in-F test (O(E)) when two rings are in reach
// and a solid edge walk per such ring, plus Dijkstra O(T log V); distance_to
// O(V log V) plus a sight test per node tried; path_to the same plus O(V).
#pragma once

#include <polyclipping/clipper.hpp>

#include <cstddef>
#include <limits>
#include <optional>
#include <random>
#include <span>
#include <utility>
#include <vector>

#include "core/vec2.hpp"
#include "offboard/layout/safe_region.hpp"
#include "offboard/nbv/grid_options.hpp"
#include "offboard/nbv/planner_params.hpp"

namespace nbvscout::nbv {

class FreeSpaceGraph {
 public:
  static constexpr double kUnreachable = std::numeric_limits<double>::infinity();

  explicit FreeSpaceGraph(const PathParams& params) : params_(params) {}

  // Builds the regions and the graph, and runs Dijkstra from `start`.
  // `walls`: the views' fitted polylines in F's frame (NbvPlanner::walls),
  // or empty; their parts deep inside F are kept off as F's solid edges are.
  // `anchors`: places the robot stood (its sensing positions, F's frame).
  void build(const layout::SafeRegion& region, core::Vec2 start, std::span<const layout::ModelSegment> walls = {},
             std::span<const core::Vec2> anchors = {});

  [[nodiscard]] bool empty() const noexcept { return nodes_region_.empty(); }
  // q strictly inside the walls' region (the robot's centre may be there).
  [[nodiscard]] bool safe(core::Vec2 q) const;
  // q inside the nodes' region (where goals are drawn).
  [[nodiscard]] bool goal_region_contains(core::Vec2 q) const;
  // q strictly inside it (as sample() draws).
  [[nodiscard]] bool goal_region_interior(core::Vec2 q) const;
  // The straight move a -> b crosses no wall edge.
  [[nodiscard]] bool visible(core::Vec2 a, core::Vec2 b);
  // A uniform random point of the goal region (rejection in its bounding
  // box, at most `tries` draws); nullopt when none was found.
  [[nodiscard]] std::optional<core::Vec2> sample(std::mt19937_64& rng, std::size_t tries = 1000) const;
  // Shortest path length from the start to q (kUnreachable if none).
  [[nodiscard]] double distance_to(core::Vec2 q);
  // The waypoints start, ..., q of that path (empty if none).
  [[nodiscard]] std::vector<core::Vec2> path_to(core::Vec2 q);
  // The point of the goal region's boundary nearest p, and that distance.
  [[nodiscard]] std::optional<core::Vec2> nearest_goal(core::Vec2 p) const;

  [[nodiscard]] std::size_t node_count() const noexcept { return nodes_.size(); }
  // Node i (0 is the start), and whether Dijkstra reached it.
  [[nodiscard]] core::Vec2 node(std::size_t i) const noexcept { return nodes_[i]; }
  [[nodiscard]] bool reached(std::size_t i) const noexcept { return dist_[i] != kUnreachable; }
  [[nodiscard]] const ClipperLib::Paths& goal_region() const noexcept { return nodes_region_; }
  [[nodiscard]] core::Vec2 start() const noexcept { return start_; }
  // False when the start could not be moved into the walls' region without
  // crossing a solid edge of F: then nothing is reachable from it, which
  // says where the robot's estimate is, not what F holds.
  [[nodiscard]] bool start_usable() const noexcept { return start_usable_; }

 private:
  [[nodiscard]] std::size_t best_parent(core::Vec2 q, double& length);
  [[nodiscard]] bool crosses_no_solid_edge(core::Vec2 a, core::Vec2 b);
  // The nearest point of the goal region's boundary that p reaches in a straight line crossing no solid edge of F.
  [[nodiscard]] std::optional<core::Vec2> clear_snap(core::Vec2 p);

  PathParams params_;
  ClipperLib::Paths walls_region_;
  ClipperLib::Paths nodes_region_;
  std::vector<core::Vec2> wa_;
  std::vector<core::Vec2> wb_;
  layout::SegmentGrid grid_{kGridOptions};
  std::vector<core::Vec2> sa_;  // F's solid edges
  std::vector<core::Vec2> sb_;
  layout::SegmentGrid solid_grid_{kGridOptions};
  std::vector<core::Vec2> ea_;  // every edge of F, to find the polylines off its boundary
  std::vector<core::Vec2> eb_;
  layout::SegmentGrid edge_grid_{kGridOptions};
  std::vector<core::Vec2> ga_;  // the goal region's outer rings' edges, to find an anchor's nearest rings
  std::vector<core::Vec2> gb_;
  std::vector<std::size_t> gring_;    // the ring (of nodes_region_) of each
  std::vector<std::size_t> gvertex_;  // and its first vertex there
  layout::SegmentGrid goal_grid_{kGridOptions};
  std::vector<core::Vec2> nodes_;  // nodes_[0] is the start
  std::vector<std::pair<std::size_t, std::size_t>> anchor_links_;  // an anchor's node and one of its snaps' (nodes_)
  std::vector<core::Vec2> tangent_u_;  // each reflex node's neighbours on its ring
  std::vector<core::Vec2> tangent_w_;
  std::vector<std::pair<double, std::size_t>> order_;
  std::vector<double> dist_;
  std::vector<std::size_t> parent_;
  core::Vec2 lo_;
  core::Vec2 hi_;
  core::Vec2 start_;
  double snap_m_ = 0.0;  // a start too near the walls is first moved to the goal region's nearest point
  bool start_usable_ = false;
};

}  // namespace nbvscout::nbv
