// Parameters of the layout model (local model, alignment, merging, small and
// transient objects, termination), with their SI units, and the one-time
// validation done at configuration. config/layout.yaml holds the same
// values (a unit test checks that they agree).
//
// Memory: a few hundred bytes. Complexity: validate() O(1).
#pragma once

#include <cstdint>
#include <numbers>
#include <string_view>

namespace nbvscout::layout {

inline constexpr double kDegree = std::numbers::pi / 180.0;

// The sensing model of Gonzalez-Banos et al. (1999): field of view alpha,
// minimal range r, maximal range R, maximal incidence eta (angle between a
// ray and the surface normal beyond which sensing is unreliable).
struct SensingModel {
  double fov_rad = 180.0 * kDegree;
  double min_range_m = 0.0;
  double max_range_m = 12.0;
  double max_incidence_rad = 60.0 * kDegree;
};

struct LocalModelParams {
  // Free curves (arcs at R, spirals, the arc at r) are polygonised with at
  // most this bearing step (rad); beam bearings are always vertices as well.
  double free_curve_step_rad = 1.0 * kDegree;
  // A scan with fewer valid beams (or beams that returned beyond R) yields
  // an empty safe region.
  std::uint16_t min_valid_beams = 10;
  // A polyline end is a real end of a surface (a wall end, a door jamb) when
  // the next valid beam beyond it is farther by at least this (m) or there is
  // no return; a nearer beam means the end is an occlusion.
  double real_end_jump_m = 0.15;
  // ... and the beams there are at most this far apart along the surface (m),
  // so that the end is known to that precision (grazing ends are not real).
  double real_end_max_spacing_m = 0.05;
  // Small objects: a run of readings no wider than small_object_max_size_m
  // whose nearest valid neighbours (looked for up to small_object_search_beams
  // beams away) are farther by at least small_object_min_depth_m, or absent.
  double small_object_max_size_m = 0.3;
  double small_object_min_depth_m = 0.3;
  std::uint16_t small_object_search_beams = 3;
  // Two consecutive readings belong to one small-object run when closer than
  // this (m) or 2.5 beam spacings at their range, whichever is larger.
  double small_object_join_m = 0.1;
  // Nothing lies nearer the sensor than this (m): the robot's own footprint
  // around the laser. Where a field-of-view edge beam saw nothing, a wall
  // seen nowhere may cross the edge ray at any range beyond it and enter the
  // field of view at a grazing angle, so f's spiral bound starts there.
  double clear_radius_m = 0.2;
};

struct AlignParams {
  // The layout segments a new view is aligned with: the polylines of the
  // last recent_views merged views and of the nearby_views other merged
  // views whose sensing positions are nearest the prior (revisits).
  std::uint16_t recent_views = 3;
  std::uint16_t nearby_views = 10;
  // Local segments that take part: at least this long (m), within this range.
  double min_segment_length_m = 0.1;
  double max_match_range_m = 15.0;
  // Hypotheses: random segment pairs, at least min_pair_angle from parallel,
  // matched to layout pairs whose angle agrees within pair_angle_tol; the
  // longest single_segments local segments also alone (parallel case); at
  // most max_hypotheses scored; the generator is the aligner's own.
  std::uint32_t samples = 40;
  std::uint32_t single_segments = 4;
  std::uint32_t max_hypotheses = 200;
  std::uint64_t seed = 1;
  double min_pair_angle_rad = 20.0 * kDegree;
  double pair_angle_tol_rad = 3.0 * kDegree;
  // Odometry pre-alignment: hypotheses farther from the prior are dropped.
  double rotation_gate_rad = 45.0 * kDegree;
  double translation_gate_m = 1.2;
  // Odometry's uncertainty per step and the weight of the prior when
  // hypotheses compete: score = matched length - prior_weight_m * d^2 / 2,
  // d the hypothesis' distance from the prior in these sigmas. The
  // translation sigma also weighs odometry in degenerate directions (below).
  double prior_rotation_sigma_rad = 15.0 * kDegree;
  double prior_translation_sigma_m = 0.15;
  double prior_weight_m = 0.2;
  // Refinement: the best keep_hypotheses coarse hypotheses are refined over
  // refine_iterations, the matching tolerance (end to line) shrinking from
  // coarse_match_distance_m to match_distance_m, directions within
  // match_angle_rad; the best is refined again over point_iterations with
  // the local readings (point to line).
  std::uint16_t keep_hypotheses = 6;
  std::uint16_t refine_iterations = 8;
  std::uint16_t point_iterations = 6;
  double coarse_match_distance_m = 0.2;
  double match_distance_m = 0.05;
  double match_angle_rad = 5.0 * kDegree;
  // Reliability: a result is reliable when the matched local length, its
  // fraction of the usable local length and the RMS residual all pass.
  double min_matched_length_m = 1.0;
  double min_quality = 0.1;
  double max_rms_m = 0.04;
  // Parallel case (a degenerate direction, ModelAligner): the matched
  // lines fix the translation along their weakest direction less well than
  // odometry does (sigma prior_translation_sigma_m), counting each matched
  // metre as one offset measurement known to match_distance_m (the
  // association's uncertainty); or with under min_along_information_m (m)
  // of perpendicular length. The lines' estimate along it is then not used:
  // the component comes from odometry and, if use_endpoints, from real
  // polyline ends matched within endpoint_gate_m (each end sigma
  // endpoint_sigma_m), weighted by their inverse variances.
  double min_along_information_m = 0.001;
  double endpoint_gate_m = 0.3;
  double endpoint_sigma_m = 0.03;
  bool use_endpoints = true;
  // What happens to a local model whose alignment is unreliable: false, it is
  // left out; true, it is merged at the odometry prior. Either way it is
  // reported and its sensing position is flagged unreliable. A replayed log
  // cannot sense again, and leaving views out starves the layout of the
  // overlap later views need (on the aces log, 354 of 440 views were then
  // left out), so the default is true.
  bool merge_unreliable = true;
};

struct MergeParams {
  // Consecutive edges of one label are fused while every dropped vertex lies
  // within this distance (m) of the fused edge.
  double solid_fuse_tolerance_m = 0.01;
  double free_fuse_tolerance_m = 0.03;
  // Rings (outer or hole) smaller than this (m^2) are dropped after a merge.
  double min_ring_area_m2 = 1e-4;
  // Transient objects: a solid edge of the model seen through by a new local
  // model deeper than transient_margin_m, over at least transient_min_length_m.
  double transient_margin_m = 0.15;
  double transient_min_length_m = 0.3;
  // Sightings of small objects closer than this (m) are one object.
  double small_object_merge_radius_m = 0.25;
};

// The pose graph of the merged views (ViewGraph, LayoutBuilder::optimise):
// odometry edges between consecutive views, an alignment edge for each
// aligned view, loop-closure edges to earlier views it overlaps, optimised
// with a robust loss and the views re-merged at the optimised poses.
struct GraphParams {
  // false: every view stays where it was merged, as the paper has it.
  bool enabled = true;
  // Odometry edge sigmas: translation floor + per metre travelled; rotation
  // floor + per radian turned + per metre travelled. A 1 m step has 15 cm,
  // as alignment.prior_translation_sigma_m says, and a 1 m step turning
  // 90 deg 16 deg, about alignment.prior_rotation_sigma_rad: the graph
  // trusts odometry as much as the aligner does, no more (odometry that
  // would outweigh alignments bends the views between loop closures).
  double odometry_sigma_m = 0.05;
  double odometry_sigma_per_m = 0.1;
  double odometry_sigma_rad = 2.0 * kDegree;
  double odometry_sigma_rad_per_rad = 0.1;
  double odometry_sigma_rad_per_m = 5.0 * kDegree;
  // Loop closure: a merged view that moved loop_min_travel_m or turned
  // loop_min_turn_rad since the last search is aligned alone with each of
  // up to loop_candidates earlier views (not its alignment.recent_views
  // predecessors) whose sensing positions lie within the sensing range R
  // and that share at least loop_min_overlap_m of polyline: the length of
  // each view's polylines within R of the other's position, the smaller of
  // the two. The edge is added when that alignment is reliable with at
  // least loop_min_quality of its usable length matched, and when it agrees
  // with the view's pose within the drift the path between the two views may
  // have built up: sigma loop_drift_sigma_m + loop_drift_sigma_per_m per
  // metre of path (and the same in rotation), chi-square at most
  // loop_gate_chi2 (99 % on 3 degrees of freedom). The rates are the
  // aligner's per-step accuracy (a few centimetres and a few tenths of a
  // degree per view, views a few metres apart) taken as a rate per metre.
  std::uint16_t loop_candidates = 3;
  double loop_min_overlap_m = 2.0;
  double loop_min_travel_m = 0.5;
  double loop_min_turn_rad = 1.0;
  double loop_min_quality = 0.3;
  double loop_drift_sigma_m = 0.03;
  double loop_drift_sigma_per_m = 0.01;
  double loop_drift_sigma_rad = 0.5 * kDegree;
  double loop_drift_sigma_rad_per_m = 0.1 * kDegree;
  double loop_gate_chi2 = 11.34;
  // The loop aligner searches this far (m) around the current estimate
  // (alignment's own gate is translation_gate_m), with loop_samples random
  // pairs: the drift a loop closes is larger than one step's.
  double loop_window_m = 1.2;
  std::uint32_t loop_samples = 40;
  // Levenberg-Marquardt iterations, and Cauchy's scale (sigmas) on every
  // edge (odometry slips too: these logs' turns are 10-40 deg wrong at times).
  std::uint32_t max_iterations = 50;
  double robust_scale = 2.0;
};

struct TerminationParams {
  double max_free_edge_m = 0.5;  // the layout is complete when no free edge is longer (m)
};

struct LayoutParams {
  SensingModel sensing;
  LocalModelParams local;
  AlignParams align;
  MergeParams merge;
  GraphParams graph;
  TerminationParams termination;
  double robot_radius_m = 0.25;  // the safe region shrunk by this is where the robot's centre may go
};

// Empty when valid, else what is wrong.
[[nodiscard]] std::string_view validate(const LayoutParams& p) noexcept;

}  // namespace nbvscout::layout
