// The next-best-view planner's parameters (config/planner.yaml), their SI
// units, and their one-time validation. Plain aggregates; the defaults are
// those of config/planner.yaml.
//
// Memory: a few dozen scalars. Complexity: validate() O(1).
#pragma once

#include <cstdint>
#include <string_view>

namespace nbvscout::nbv {

// The defaults are config/sensing.yaml's (tests/config checks they agree).
struct PlannerSensing {
  double min_range_m = 0.0;                       // r
  double max_range_m = 8.0;                       // R
  double max_incidence_rad = 1.0471975511965976;  // eta, 60 deg
  double fov_rad = 3.141592653589793;             // alpha: not used (a view is 360 deg), read with sensing.yaml
};

struct CandidateParams {
  std::uint32_t samples = 200;
  std::uint64_t seed = 1;
  std::uint32_t rays = 72;
  double min_overlap_m = 1.0;
  // Known walls count towards the overlap up to this range (m, at least R):
  // the laser's physical range, to which the robot fits the polylines the
  // aligner matches (the LMS 2xx reaches 8.18 m in mm mode).
  double overlap_range_m = 8.0;
  // Gaps between fitted walls narrower than this block the new-space
  // estimate's rays (m): polylines end short of the corners they meet at.
  double wall_gap_m = 0.2;
  // The best `refine_top` candidates by goodness are estimated again with
  // `refine_rays` rays before one is chosen (0: no refinement): the argmax
  // over hundreds of coarse estimates picks the one whose few rays slipped
  // through a crack most, and a finer fan measures how wide the crack is.
  std::uint32_t refine_rays = 720;
  std::uint32_t refine_top = 10;
  double min_gain_m = 0.5;
  double min_gain_m2 = 1.0;  // new area a candidate must see; none that passes the other filters does: complete
  double lambda_per_m = 0.2;
  double revisit_radius_m = 0.3;  // samples this close to a past sensing position or a failed goal are dropped
};

struct PathParams {
  double robot_radius_m = 0.25;
  double clearance_m = 0.1;
  double simplify_m = 0.02;
};

struct FrontierParams {
  double min_length_m = 0.5;
  double potential_scale = 3.0;
  double gain_scale = 1.0;
  double blacklist_radius_m = 0.3;
};

struct ExplorationParams {
  std::uint32_t max_views = 200;
  std::uint16_t beams = 361;
};

// Which planner chooses the next sensing position: the NBV planner, or one
// of the frontier baselines (frontier_planner.hpp), all on the same F.
enum class Strategy : std::uint8_t { kNbv, kNearestFrontier, kExploreLite };

[[nodiscard]] constexpr const char* describe(Strategy s) noexcept {
  switch (s) {
    case Strategy::kNbv:
      return "nbv";
    case Strategy::kNearestFrontier:
      return "nearest-frontier";
    case Strategy::kExploreLite:
      return "explore-lite";
  }
  return "unknown";
}

struct PlannerParams {
  Strategy strategy = Strategy::kNbv;
  PlannerSensing sensing;
  CandidateParams candidates;
  PathParams path;
  double max_free_edge_m = 0.5;  // termination
  FrontierParams frontier;
  ExplorationParams exploration;
};

// Empty when valid, else what is wrong (naming the key).
[[nodiscard]] std::string_view validate(const PlannerParams& p) noexcept;

}  // namespace nbvscout::nbv
