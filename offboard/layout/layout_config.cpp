#include "offboard/layout/layout_config.hpp"

#include <array>

#include "yaml_config/field_table.hpp"

namespace nbvscout::layout {

namespace {

using yaml_config::field;
using C = LayoutConfig;
using P = LayoutParams;

constexpr yaml_config::Range kAny{};

// layout.yaml; every key optional (the structs' initialisers are the
// defaults); the ranges are validate()'s and fit::validate()'s, after the read.
constexpr std::array<yaml_config::Field<C>, 76> kFields{
    field<&C::layout, &P::sensing, &SensingModel::fov_rad>("sensing.fov_rad", "rad", kAny, "alpha: the scan's field of view"),
    field<&C::layout, &P::sensing, &SensingModel::min_range_m>("sensing.min_range_m", "m", kAny, "r: shorter returns are dropped"),
    field<&C::layout, &P::sensing, &SensingModel::max_range_m>("sensing.max_range_m", "m", kAny, "R: longest return trusted"),
    field<&C::layout, &P::sensing, &SensingModel::max_incidence_rad>("sensing.max_incidence_rad", "rad", kAny, "eta: most grazing incidence trusted"),
    field<&C::layout, &P::local, &LocalModelParams::free_curve_step_rad>("local_model.free_curve_step_rad", "rad", kAny, "bearing step polygonising free arcs and spirals"),
    field<&C::layout, &P::local, &LocalModelParams::min_valid_beams>("local_model.min_valid_beams", "", kAny, "fewer valid (or beyond-R) beams: empty safe region"),
    field<&C::layout, &P::local, &LocalModelParams::real_end_jump_m>("local_model.real_end_jump_m", "m", kAny, "next beam this much farther: a real surface end"),
    field<&C::layout, &P::local, &LocalModelParams::real_end_max_spacing_m>("local_model.real_end_max_spacing_m", "m", kAny, "... with beams this close along the surface"),
    field<&C::layout, &P::local, &LocalModelParams::small_object_max_size_m>("local_model.small_object_max_size_m", "m", kAny, "widest small object"),
    field<&C::layout, &P::local, &LocalModelParams::small_object_min_depth_m>("local_model.small_object_min_depth_m", "m", kAny, "neighbours this much farther around a small object"),
    field<&C::layout, &P::local, &LocalModelParams::small_object_search_beams>("local_model.small_object_search_beams", "", kAny, "beams searched for those neighbours"),
    field<&C::layout, &P::local, &LocalModelParams::small_object_join_m>("local_model.small_object_join_m", "m", kAny, "readings this close are one small-object run"),
    field<&C::layout, &P::local, &LocalModelParams::clear_radius_m>("local_model.clear_radius_m", "m", kAny, "nothing nearer the laser (the robot's footprint)"),
    field<&C::layout, &P::align, &AlignParams::recent_views>("alignment.recent_views", "", kAny, "reference: the last merged views"),
    field<&C::layout, &P::align, &AlignParams::nearby_views>("alignment.nearby_views", "", kAny, "... and the merged views nearest the prior"),
    field<&C::layout, &P::align, &AlignParams::min_segment_length_m>("alignment.min_segment_length_m", "m", kAny, "shorter local segments take no part"),
    field<&C::layout, &P::align, &AlignParams::max_match_range_m>("alignment.max_match_range_m", "m", kAny, "farther local segments take no part"),
    field<&C::layout, &P::align, &AlignParams::samples>("alignment.samples", "", kAny, "random segment pairs per alignment"),
    field<&C::layout, &P::align, &AlignParams::single_segments>("alignment.single_segments", "", kAny, "longest local segments also matched alone"),
    field<&C::layout, &P::align, &AlignParams::max_hypotheses>("alignment.max_hypotheses", "", kAny, "hypotheses scored at most"),
    field<&C::layout, &P::align, &AlignParams::seed>("alignment.seed", "", kAny, "the aligner's random generator seed"),
    field<&C::layout, &P::align, &AlignParams::min_pair_angle_rad>("alignment.min_pair_angle_rad", "rad", kAny, "pairs at least this far from parallel"),
    field<&C::layout, &P::align, &AlignParams::pair_angle_tol_rad>("alignment.pair_angle_tol_rad", "rad", kAny, "pair angles agree within this"),
    field<&C::layout, &P::align, &AlignParams::rotation_gate_rad>("alignment.rotation_gate_rad", "rad", kAny, "hypotheses rotated farther from the prior are dropped"),
    field<&C::layout, &P::align, &AlignParams::translation_gate_m>("alignment.translation_gate_m", "m", kAny, "hypotheses moved farther from the prior are dropped"),
    field<&C::layout, &P::align, &AlignParams::prior_rotation_sigma_rad>("alignment.prior_rotation_sigma_rad", "rad", kAny, "odometry's rotation uncertainty per step"),
    field<&C::layout, &P::align, &AlignParams::prior_translation_sigma_m>("alignment.prior_translation_sigma_m", "m", kAny, "odometry's translation uncertainty per step"),
    field<&C::layout, &P::align, &AlignParams::prior_weight_m>("alignment.prior_weight_m", "m", kAny, "the prior's weight when hypotheses compete"),
    field<&C::layout, &P::align, &AlignParams::keep_hypotheses>("alignment.keep_hypotheses", "", kAny, "coarse hypotheses refined"),
    field<&C::layout, &P::align, &AlignParams::refine_iterations>("alignment.refine_iterations", "", kAny, "end-to-line refinement iterations"),
    field<&C::layout, &P::align, &AlignParams::point_iterations>("alignment.point_iterations", "", kAny, "point-to-line refinement iterations"),
    field<&C::layout, &P::align, &AlignParams::coarse_match_distance_m>("alignment.coarse_match_distance_m", "m", kAny, "first matching tolerance"),
    field<&C::layout, &P::align, &AlignParams::match_distance_m>("alignment.match_distance_m", "m", kAny, "last matching tolerance"),
    field<&C::layout, &P::align, &AlignParams::match_angle_rad>("alignment.match_angle_rad", "rad", kAny, "matched directions agree within this"),
    field<&C::layout, &P::align, &AlignParams::min_matched_length_m>("alignment.min_matched_length_m", "m", kAny, "reliable: matched local length at least this"),
    field<&C::layout, &P::align, &AlignParams::min_quality>("alignment.min_quality", "", kAny, "reliable: matched share of the usable local length"),
    field<&C::layout, &P::align, &AlignParams::max_rms_m>("alignment.max_rms_m", "m", kAny, "reliable: RMS residual at most this"),
    field<&C::layout, &P::align, &AlignParams::min_along_information_m>("alignment.min_along_information_m", "m", kAny, "parallel case below this perpendicular length (a numerical floor)"),
    field<&C::layout, &P::align, &AlignParams::endpoint_gate_m>("alignment.endpoint_gate_m", "m", kAny, "real polyline ends matched within this"),
    field<&C::layout, &P::align, &AlignParams::endpoint_sigma_m>("alignment.endpoint_sigma_m", "m", kAny, "uncertainty of one matched real end along the degenerate direction"),
    field<&C::layout, &P::align, &AlignParams::use_endpoints>("alignment.use_endpoints", "", kAny, "the parallel case uses real ends"),
    field<&C::layout, &P::align, &AlignParams::merge_unreliable>("alignment.merge_unreliable", "", kAny, "merge unreliable views at the odometry prior"),
    field<&C::layout, &P::merge, &MergeParams::solid_fuse_tolerance_m>("merge.solid_fuse_tolerance_m", "m", kAny, "solid edges fused within this"),
    field<&C::layout, &P::merge, &MergeParams::free_fuse_tolerance_m>("merge.free_fuse_tolerance_m", "m", kAny, "free edges fused within this"),
    field<&C::layout, &P::merge, &MergeParams::min_ring_area_m2>("merge.min_ring_area_m2", "m^2", kAny, "smaller rings are dropped after a merge"),
    field<&C::layout, &P::merge, &MergeParams::transient_margin_m>("merge.transient_margin_m", "m", kAny, "a solid edge seen through this deep is transient"),
    field<&C::layout, &P::merge, &MergeParams::transient_min_length_m>("merge.transient_min_length_m", "m", kAny, "... over at least this length"),
    field<&C::layout, &P::merge, &MergeParams::small_object_merge_radius_m>("merge.small_object_merge_radius_m", "m", kAny, "small-object sightings this close are one"),
    field<&C::layout, &P::graph, &GraphParams::enabled>("graph.enabled", "", kAny, "keep a pose graph of the views, close loops, optimise and re-merge"),
    field<&C::layout, &P::graph, &GraphParams::odometry_sigma_m>("graph.odometry_sigma_m", "m", kAny, "odometry edge: translation sigma floor"),
    field<&C::layout, &P::graph, &GraphParams::odometry_sigma_per_m>("graph.odometry_sigma_per_m", "m/m", kAny, "... plus this per metre travelled"),
    field<&C::layout, &P::graph, &GraphParams::odometry_sigma_rad>("graph.odometry_sigma_rad", "rad", kAny, "odometry edge: rotation sigma floor"),
    field<&C::layout, &P::graph, &GraphParams::odometry_sigma_rad_per_rad>("graph.odometry_sigma_rad_per_rad", "rad/rad", kAny, "... plus this per radian turned"),
    field<&C::layout, &P::graph, &GraphParams::odometry_sigma_rad_per_m>("graph.odometry_sigma_rad_per_m", "rad/m", kAny, "... plus this per metre travelled"),
    field<&C::layout, &P::graph, &GraphParams::loop_candidates>("graph.loop_candidates", "", kAny, "earlier views a new view is aligned with for loop closure, at most"),
    field<&C::layout, &P::graph, &GraphParams::loop_min_overlap_m>("graph.loop_min_overlap_m", "m", kAny, "polyline two views share within R, at least"),
    field<&C::layout, &P::graph, &GraphParams::loop_min_travel_m>("graph.loop_min_travel_m", "m", kAny, "search again after moving this far ..."),
    field<&C::layout, &P::graph, &GraphParams::loop_min_turn_rad>("graph.loop_min_turn_rad", "rad", kAny, "... or turning this far"),
    field<&C::layout, &P::graph, &GraphParams::loop_min_quality>("graph.loop_min_quality", "", kAny, "a loop edge's alignment matches at least this share"),
    field<&C::layout, &P::graph, &GraphParams::loop_drift_sigma_m>("graph.loop_drift_sigma_m", "m", kAny, "loop gate: drift between two views, floor"),
    field<&C::layout, &P::graph, &GraphParams::loop_drift_sigma_per_m>("graph.loop_drift_sigma_per_m", "m/m", kAny, "... plus this per metre of path between them"),
    field<&C::layout, &P::graph, &GraphParams::loop_drift_sigma_rad>("graph.loop_drift_sigma_rad", "rad", kAny, "loop gate: rotation drift, floor"),
    field<&C::layout, &P::graph, &GraphParams::loop_drift_sigma_rad_per_m>("graph.loop_drift_sigma_rad_per_m", "rad/m", kAny, "... plus this per metre of path"),
    field<&C::layout, &P::graph, &GraphParams::loop_gate_chi2>("graph.loop_gate_chi2", "", kAny, "a loop disagreeing with the graph beyond this chi-square is left out"),
    field<&C::layout, &P::graph, &GraphParams::loop_window_m>("graph.loop_window_m", "m", kAny, "the loop aligner searches this far around the estimate"),
    field<&C::layout, &P::graph, &GraphParams::loop_samples>("graph.loop_samples", "", kAny, "random segment pairs per loop alignment"),
    field<&C::layout, &P::graph, &GraphParams::max_iterations>("graph.max_iterations", "", kAny, "Levenberg-Marquardt iterations at most"),
    field<&C::layout, &P::graph, &GraphParams::robust_scale>("graph.robust_scale", "", kAny, "Cauchy scale of alignment and loop edges, in sigmas"),
    field<&C::layout, &P::termination, &TerminationParams::max_free_edge_m>("termination.max_free_edge_m", "m", kAny, "complete when no free edge is longer"),
    field<&C::layout, &P::robot_radius_m>("robot.radius_m", "m", kAny, "F shrunk by this is where the robot's centre may go"),
    field<&C::fit, &fit::FitParams::epsilon_m>("fit.epsilon_m", "m", kAny, "polyline error bound"),
    field<&C::fit, &fit::FitParams::breakpoint_lambda_rad>("fit.breakpoint_lambda_rad", "rad", kAny, "breakpoint detector's grazing angle"),
    field<&C::fit, &fit::FitParams::range_sigma_m>("fit.range_sigma_m", "m", kAny, "range noise of the laser"),
    field<&C::fit, &fit::FitParams::max_gap_beams>("fit.max_gap_beams", "", kAny, "invalid beams bridged inside a cluster"),
    field<&C::fit, &fit::FitParams::min_cluster_points>("fit.min_cluster_points", "", kAny, "smaller clusters are dropped"),
    field<&C::fit, &fit::FitParams::refine_vertices>("fit.refine_vertices", "", kAny, "refine the polyline vertices"),
};

}  // namespace

std::optional<LayoutConfig> parse_layout_config(std::string_view yaml, std::string& error) {
  LayoutConfig c;
  try {
    error = yaml_config::read_table<C>(YAML::Load(std::string(yaml)), kFields, c, "", yaml_config::Presence::kOptional);
  } catch (const YAML::Exception& e) {
    error = std::string("YAML: ") + e.what();
  }
  if (!error.empty()) return std::nullopt;
  if (const std::string_view e = validate(c.layout); !e.empty()) {
    error = std::string(e);
    return std::nullopt;
  }
  if (const fit::ParamError e = fit::validate(c.fit); e != fit::ParamError::kOk) {
    error = std::string("fit: ") + std::string(fit::describe(e));
    return std::nullopt;
  }
  return c;
}

std::optional<LayoutConfig> load_layout_config(const std::filesystem::path& path, std::string& error) {
  const std::optional<YAML::Node> root = yaml_config::load_composed(path, error);
  if (!root) return std::nullopt;
  std::optional<LayoutConfig> c = parse_layout_config(yaml_config::emit(*root), error);
  if (!c) error = path.string() + ": " + error;
  return c;
}

std::string dump_layout_config(const LayoutConfig& config) { return yaml_config::dump_table<C>(kFields, config); }

void print_layout_config(std::ostream& out, const LayoutConfig& c, const std::string& prefix,
                         const yaml_config::Origins& origins) {
  yaml_config::print_table<C>(out, kFields, c, prefix, origins);
}

}  // namespace nbvscout::layout
