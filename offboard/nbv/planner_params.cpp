#include "offboard/nbv/planner_params.hpp"

#include <numbers>

namespace nbvscout::nbv {

std::string_view validate(const PlannerParams& p) noexcept {
  if (p.strategy != Strategy::kNbv && p.strategy != Strategy::kNearestFrontier && p.strategy != Strategy::kExploreLite) {
    return "strategy must be nbv, nearest-frontier or explore-lite";
  }
  const PlannerSensing& s = p.sensing;
  if (!(s.min_range_m >= 0.0 && s.max_range_m > s.min_range_m && s.max_range_m <= 1000.0)) {
    return "sensing: need 0 <= min_range_m < max_range_m <= 1000 m";
  }
  if (!(s.fov_rad > 0.0 && s.fov_rad <= 2.0 * std::numbers::pi)) return "sensing.fov_rad must be in (0, 2 pi] rad";
  if (!(s.max_incidence_rad > 0.0 && s.max_incidence_rad < std::numbers::pi / 2.0)) {
    return "sensing.max_incidence_rad must be in (0, pi/2) rad";
  }
  const CandidateParams& c = p.candidates;
  if (c.samples == 0 || c.samples > 100000) return "candidates.samples must be in 1..100000";
  if (c.rays < 4 || c.rays > 3600) return "candidates.rays must be in 4..3600";
  if (!(c.min_overlap_m >= 0.0)) return "candidates.min_overlap_m must be >= 0 m";
  if (!(c.overlap_range_m >= 0.0 && c.overlap_range_m <= 1000.0)) return "candidates.overlap_range_m must be in [0, 1000] m";
  if (!(c.wall_gap_m >= 0.0 && c.wall_gap_m <= 1.0)) return "candidates.wall_gap_m must be in [0, 1] m";
  if (c.refine_rays != 0 && (c.refine_rays < 4 || c.refine_rays > 7200)) return "candidates.refine_rays must be 0 or in 4..7200";
  if (c.refine_top > 1000) return "candidates.refine_top must be in 0..1000";
  if (!(c.min_gain_m >= 0.0)) return "candidates.min_gain_m must be >= 0 m";
  if (!(c.min_gain_m2 >= 0.0)) return "candidates.min_gain_m2 must be >= 0 m^2";
  if (!(c.lambda_per_m >= 0.0)) return "candidates.lambda_per_m must be >= 0 1/m";
  if (!(c.revisit_radius_m >= 0.0)) return "candidates.revisit_radius_m must be >= 0 m";
  const PathParams& a = p.path;
  if (!(a.robot_radius_m > 0.0 && a.robot_radius_m < 5.0)) return "path.robot_radius_m must be in (0, 5) m";
  if (!(a.clearance_m > 0.0 && a.clearance_m < 1.0)) return "path.clearance_m must be in (0, 1) m";
  if (!(a.simplify_m >= 0.0 && a.simplify_m < a.clearance_m)) return "path.simplify_m must be in [0, clearance_m) m";
  if (!(p.max_free_edge_m >= 0.0)) return "termination.max_free_edge_m must be >= 0 m";
  const FrontierParams& f = p.frontier;
  if (!(f.min_length_m >= 0.0)) return "frontier.min_length_m must be >= 0 m";
  if (!(f.potential_scale >= 0.0 && f.gain_scale >= 0.0)) return "frontier scales must be >= 0";
  if (!(f.blacklist_radius_m >= 0.0)) return "frontier.blacklist_radius_m must be >= 0 m";
  const ExplorationParams& e = p.exploration;
  if (e.max_views == 0) return "exploration.max_views must be >= 1";
  if (e.beams < 2 || e.beams > 401) return "exploration.beams must be in 2..401";
  return {};
}

}  // namespace nbvscout::nbv
