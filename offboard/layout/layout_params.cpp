#include "offboard/layout/layout_params.hpp"

#include <cmath>

namespace nbvscout::layout {

namespace {

bool positive(double v) { return std::isfinite(v) && v > 0.0; }
bool non_negative(double v) { return std::isfinite(v) && v >= 0.0; }

}  // namespace

std::string_view validate(const LayoutParams& p) noexcept {
  const SensingModel& s = p.sensing;
  if (!(positive(s.fov_rad) && s.fov_rad <= std::numbers::pi + 1e-9)) return "sensing.fov_rad must be in (0, pi]";
  if (!non_negative(s.min_range_m)) return "sensing.min_range_m must be >= 0";
  if (!(positive(s.max_range_m) && s.max_range_m > s.min_range_m)) return "sensing.max_range_m must exceed min_range_m";
  if (!(positive(s.max_incidence_rad) && s.max_incidence_rad < 89.5 * kDegree)) {
    return "sensing.max_incidence_rad must be in (0, 89.5 deg)";
  }
  const LocalModelParams& l = p.local;
  if (!(positive(l.free_curve_step_rad) && l.free_curve_step_rad <= 10.0 * kDegree)) {
    return "local.free_curve_step_rad must be in (0, 10 deg]";
  }
  if (!positive(l.real_end_jump_m) || !positive(l.real_end_max_spacing_m)) {
    return "local.real_end_jump_m and real_end_max_spacing_m must be > 0";
  }
  if (!positive(l.small_object_max_size_m) || !positive(l.small_object_min_depth_m) ||
      !positive(l.small_object_join_m)) {
    return "local.small_object_* distances must be > 0";
  }
  if (!positive(l.clear_radius_m)) return "local.clear_radius_m must be > 0";
  const AlignParams& a = p.align;
  if (a.recent_views == 0) return "align.recent_views must be > 0";
  if (a.samples == 0 || a.max_hypotheses == 0) return "align.samples and max_hypotheses must be > 0";
  if (!positive(a.max_match_range_m)) return "align.max_match_range_m must be > 0";
  if (!positive(a.prior_rotation_sigma_rad) || !positive(a.prior_translation_sigma_m) ||
      !non_negative(a.prior_weight_m)) {
    return "align prior sigmas must be > 0 and prior_weight_m >= 0";
  }
  if (!non_negative(a.min_segment_length_m)) return "align.min_segment_length_m must be >= 0";
  if (!(positive(a.min_pair_angle_rad) && a.min_pair_angle_rad < 80.0 * kDegree)) {
    return "align.min_pair_angle_rad must be in (0, 80 deg)";
  }
  if (!positive(a.pair_angle_tol_rad) || !positive(a.rotation_gate_rad) || !positive(a.translation_gate_m)) {
    return "align tolerances and gates must be > 0";
  }
  if (!(positive(a.match_distance_m) && a.coarse_match_distance_m >= a.match_distance_m)) {
    return "align.coarse_match_distance_m must be >= match_distance_m > 0";
  }
  if (!positive(a.match_angle_rad)) return "align.match_angle_rad must be > 0";
  if (a.refine_iterations == 0 || a.keep_hypotheses == 0) return "align.refine_iterations and keep_hypotheses must be > 0";
  if (!non_negative(a.min_matched_length_m) || !(a.min_quality >= 0.0 && a.min_quality <= 1.0) ||
      !positive(a.max_rms_m)) {
    return "align reliability thresholds out of range";
  }
  if (!positive(a.min_along_information_m) || !positive(a.endpoint_gate_m) || !positive(a.endpoint_sigma_m)) {
    return "align parallel-case parameters must be > 0";
  }
  const MergeParams& m = p.merge;
  if (!positive(m.solid_fuse_tolerance_m) || !positive(m.free_fuse_tolerance_m)) return "merge fuse tolerances must be > 0";
  if (!non_negative(m.min_ring_area_m2)) return "merge.min_ring_area_m2 must be >= 0";
  if (!positive(m.transient_margin_m) || !positive(m.transient_min_length_m) ||
      !positive(m.small_object_merge_radius_m)) {
    return "merge transient and small-object distances must be > 0";
  }
  const GraphParams& g = p.graph;
  if (!positive(g.odometry_sigma_m) || !non_negative(g.odometry_sigma_per_m) || !positive(g.odometry_sigma_rad) ||
      !non_negative(g.odometry_sigma_rad_per_rad) || !non_negative(g.odometry_sigma_rad_per_m)) {
    return "graph odometry sigmas must be > 0 (floors) and >= 0 (rates)";
  }
  if (!non_negative(g.loop_min_overlap_m) || !non_negative(g.loop_min_travel_m) || !non_negative(g.loop_min_turn_rad)) {
    return "graph.loop_min_* must be >= 0";
  }
  if (!(g.loop_min_quality >= 0.0 && g.loop_min_quality <= 1.0)) return "graph.loop_min_quality must be in [0, 1]";
  if (!positive(g.loop_drift_sigma_m) || !positive(g.loop_drift_sigma_rad) || !non_negative(g.loop_drift_sigma_per_m) ||
      !non_negative(g.loop_drift_sigma_rad_per_m) || !positive(g.loop_gate_chi2)) {
    return "graph.loop_drift_sigma_* must be > 0 (floors) and >= 0 (rates), and loop_gate_chi2 > 0";
  }
  if (g.max_iterations == 0 || !positive(g.robust_scale)) return "graph.max_iterations and robust_scale must be > 0";
  if (!positive(p.termination.max_free_edge_m)) return "termination.max_free_edge_m must be > 0";
  if (!non_negative(p.robot_radius_m)) return "robot_radius_m must be >= 0";
  return {};
}

}  // namespace nbvscout::layout
