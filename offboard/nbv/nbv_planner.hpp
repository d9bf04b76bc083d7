// NbvPlanner: the next-best-view planner of Gonzalez-Banos et al. (1999),
// section 4. From the model built so far, M = (P, F), and the robot's
// position it
//   1. stops when no free edge of F is longer than max_free_edge_m (the
//      termination test, SafeRegion::termination), or when each longer one
//      is closed because no reachable position can observe it under r, R and
//      eta, or lies in front of a wall already fitted (FreeEdgeCloser:
//      grazing slivers along walls, gaps narrower than the robot); closed
//      edges are no gain and draw no samples;
//   2. draws `samples` random positions in F shrunk by the robot radius plus
//      clearance (FreeSpaceGraph), as an art-gallery sampler would: half
//      uniformly in it, half within R / 2 of a point drawn uniformly along
//      the free edges still open (so a large, mostly explored F still
//      yields samples that see its few open frontiers);
//   3. keeps a sample q only if the known walls it sees under r, eta and
//      the laser's range (the merged views' polylines, ViewEstimator)
//      exceed min_overlap_m (so alignment will work at q) and its new-space
//      estimate (summed ray length) exceeds min_gain_m (ViewEstimator), and
//      its new area reaches min_gain_m2; when samples pass the overlap
//      filter but none both sees more than min_gain_m and adds min_gain_m2
//      (and no sample that would have failed only the overlap filter, and
//      the robot's start is usable; a sample no path reaches counts only if
//      its component of the goal region holds neither a node the robot
//      reaches nor a place it sensed from: space behind a gap narrower than
//      the robot), the run is complete, its open long
//      free edges closed as
//      negligible-gain: a view there would add less than the thresholds (a
//      building's run otherwise spends its last tens of views on tenths of
//      a square metre each, or ends no-candidate beside slivers no view
//      sees into);
//   4. scores q by goodness = A * exp(-lambda * L), with A the unexplored
//      area its rays' sectors see beyond F (coverage counts area, so area
//      rather than the paper's summed ray length), L the shortest
//      path length from the robot to q inside shrunk F (visibility graph +
//      Dijkstra), so the robot does not go back and forth between regions
//      of similar potential;
//   5. estimates the refine_top best by goodness again with refine_rays
//      rays (the laser's 0.5 deg) and takes the best by that goodness,
//      dropping those that no longer add min_gain_m2 (the next ones are
//      taken then). The argmax over hundreds of coarse 5 deg estimates is
//      biased: it picks the sample one of whose rays slipped through a
//      crack in F's boundary and the walls out to R, a whole 5 deg sector
//      that the crack's real width does not open (late in a building's run
//      such views were chosen one after another, for a hundredth of their
//      estimate); the finer fan measures the crack;
//   6. returns the best q and its waypoint path.
// Samples within revisit_radius_m of a past sensing position or of a goal
// the robot failed to reach are dropped: a view from the same place adds
// nothing, and a failed goal would be chosen again.
// Candidates are scored in decreasing area, and scoring stops when an area
// falls below the refine_top-th best goodness found (exp(-lambda L) <= 1),
// so the paths of most candidates are never computed. The sampler is a Mersenne Twister
// seeded once, so a run is deterministic for a seed.
//
// scored() keeps, for a monitor, the candidates of the last plan whose
// goodness was computed (position, gain, goodness).
//
// Memory: the estimator's, graph's and closer's indexes (see them), O(E) for F's E
// edges and the open free edges, plus the samples. Complexity per plan:
// O(E log E) for the indexes, the graph build (see FreeSpaceGraph), the
// closer's decision (see FreeEdgeCloser),
// samples * rays ray casts, at most 50 point-in-region tests per
// near-frontier sample, one distance query per candidate scored, and
// refine_rays ray casts per refined candidate (refine_top per round; a
// round drops them all or ends the choice).
#pragma once

#include <cstddef>
#include <cstdint>
#include <random>
#include <span>
#include <vector>

#include "offboard/layout/safe_region.hpp"
#include "offboard/layout/layout_model.hpp"
#include "offboard/nbv/free_edge_closer.hpp"
#include "offboard/nbv/free_space_graph.hpp"
#include "offboard/nbv/plan.hpp"
#include "offboard/nbv/planner_params.hpp"
#include "offboard/nbv/view_estimator.hpp"

namespace nbvscout::nbv {

struct ScoredCandidate {
  core::Vec2 q;
  double gain_m2 = 0.0;   // new-area estimate (m^2)
  double goodness = 0.0;  // gain_m2 * exp(-lambda * path length)
};

class NbvPlanner {
 public:
  // `params` must have passed validate().
  explicit NbvPlanner(const PlannerParams& params);

  // `avoid`: past sensing positions and goals that could not be reached.
  // `walls`: the layout's fitted polylines in F's frame (walls()), for the
  // closer's wall-behind test and the overlap estimate (F's solid edges without them).
  // `visited`: where the views were sensed from, in F's frame as it is now:
  // the run is complete only if no closed edge would open seen from them
  // (FreeEdgeCloser::decide), else the plan says no-candidate.
  Plan plan(const layout::SafeRegion& region, core::Vec2 position, std::span<const core::Vec2> avoid = {},
            std::span<const layout::ModelSegment> walls = {}, std::span<const core::Vec2> visited = {});

  // The polylines of every merged view of `model` in F's frame, small objects left out.
  static void walls(const layout::LayoutModel& model, std::vector<layout::ModelSegment>& out);

  [[nodiscard]] const std::vector<ScoredCandidate>& scored() const noexcept { return scored_; }
  [[nodiscard]] ViewEstimator& estimator() noexcept { return estimator_; }
  [[nodiscard]] FreeSpaceGraph& graph() noexcept { return graph_; }

 private:
  struct Candidate {
    core::Vec2 q;
    ViewEstimate view;
  };
  struct Ranked {
    double goodness = 0.0;
    std::size_t index = 0;  // into candidates_
  };

  PlannerParams params_;
  std::mt19937_64 rng_;
  ViewEstimator estimator_;
  ViewEstimator refined_;  // refine_rays rays, for the best candidates only
  FreeSpaceGraph graph_;
  FreeEdgeCloser closer_;
  std::vector<Candidate> candidates_;
  std::vector<core::Vec2> frontier_a_;  // free edges longer than the termination threshold
  std::vector<core::Vec2> frontier_b_;
  std::vector<double> frontier_cum_;      // their cumulative length
  std::vector<ScoredCandidate> scored_;
  std::vector<double> length_;        // per candidate: path length, -1 until computed
  std::vector<std::uint8_t> dropped_;  // per candidate: unreachable, or refined below the gain threshold
  std::vector<Ranked> top_;           // the best refine_top by coarse goodness
};

}  // namespace nbvscout::nbv
