// Parameters of the layout model (local model, alignment, merging, small and
// transient objects, termination), with their SI units, and the one-time
// validation done at configuration. config/layout.yaml holds the same
// values; the defaults here are the ones it documents.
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
  double max_range_m = 8.0;
  double max_incidence_rad = 70.0 * kDegree;
};

struct LocalModelParams {
  // Free curves (arcs at R, spirals, the arc at r) are polygonised with at
  // most this bearing step (rad); beam bearings are always vertices as well.
  double free_curve_step_rad = 1.0 * kDegree;
  // Solid pieces are moved this far (m) towards the sensor before f is
  // built, so that the union of many views (which keeps the outermost copy
  // of every wall) does not push walls outwards by their noise.
  double solid_offset_m = 0.0;
  // A scan with fewer valid beams yields an empty safe region.
  std::uint16_t min_valid_beams = 10;
  // A polyline end is a real end of a surface (a wall end, a door jamb) when
  // the next valid beam beyond it is farther by at least this (m) or there is
  // no return; a nearer beam means the end is an occlusion.
  double real_end_jump_m = 0.15;
  // Small objects: a run of readings no wider than small_object_max_size_m
  // whose nearest valid neighbours (looked for up to small_object_search_beams
  // beams away) are farther by at least small_object_min_depth_m, or absent.
  double small_object_max_size_m = 0.3;
  double small_object_min_depth_m = 0.3;
  std::uint16_t small_object_search_beams = 3;
  // Two consecutive readings belong to one small-object run when closer than
  // this (m).
  double small_object_join_m = 0.1;
};

struct AlignParams {
  // The layout segments a new view is aligned with: the polylines of the
  // last recent_views merged views and of the nearby_views other merged
  // views whose sensing positions are nearest the prior (revisits).
  std::uint16_t recent_views = 3;
  std::uint16_t nearby_views = 10;
  std::uint32_t samples = 80;            // random segment pairs drawn per alignment
  std::uint32_t single_segments = 4;     // longest local segments also matched alone (parallel case)
  std::uint32_t max_hypotheses = 400;    // hypotheses scored per alignment, at most
  double max_match_range_m = 15.0;       // local segments farther from the sensor are not matched
  std::uint64_t seed = 1;                // of the aligner's own generator (reproducible runs)
  double min_segment_length_m = 0.25;    // shorter local segments are not matched
  double min_pair_angle_rad = 20.0 * kDegree;  // a sampled pair must be at least this far from parallel
  double pair_angle_tol_rad = 3.0 * kDegree;   // |angle(v1, v2) - angle(u1, u2)| for a candidate pair
  double rotation_gate_rad = 45.0 * kDegree;   // hypotheses farther from the odometry prior are dropped
  double translation_gate_m = 1.2;
  // Odometry's uncertainty per step and the weight of the prior when
  // hypotheses compete: score = matched length - prior_weight_m * d^2 / 2,
  // d the hypothesis' distance from the prior in these sigmas.
  double prior_rotation_sigma_rad = 5.0 * kDegree;
  double prior_translation_sigma_m = 0.15;
  double prior_weight_m = 0.2;
  double coarse_match_distance_m = 0.2;  // matching tolerance of the first refinement pass
  double match_distance_m = 0.05;        // final matching tolerance (endpoint to line)
  double match_angle_rad = 5.0 * kDegree;
  std::uint16_t refine_iterations = 8;
  // Final refinement of the best hypothesis with the local model's readings
  // against the layout's segments (point to line), within match_distance_m.
  std::uint16_t point_iterations = 6;
  std::uint16_t keep_hypotheses = 6;     // best coarse hypotheses refined per alignment
  // Reliability: a result is reliable when the matched local length, its
  // fraction of the usable local length and the RMS residual all pass.
  double min_matched_length_m = 1.5;
  double min_quality = 0.2;
  double max_rms_m = 0.04;
  // Parallel case: the matched segments constrain the translation along their
  // common direction with less than this much perpendicular length (m).
  double min_along_information_m = 0.3;
  double endpoint_gate_m = 0.3;          // |along offset| of an endpoint pair in the parallel case
  bool use_endpoints = false;
  // What happens to a local model whose alignment is unreliable: false, it is
  // left out; true, it is merged at the best pose found (the aligned one, or
  // the odometry prior when nothing matched). Either way it is reported and
  // its sensing position is flagged unreliable. A replayed log cannot sense
  // again, and leaving views out starves the layout of the overlap later
  // views need, so config/layout.yaml sets true for log replays.
  bool merge_unreliable = false;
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

struct TerminationParams {
  double max_free_edge_m = 0.5;  // the layout is complete when no free edge is longer (m)
};

struct LayoutParams {
  SensingModel sensing;
  LocalModelParams local;
  AlignParams align;
  MergeParams merge;
  TerminationParams termination;
  double robot_radius_m = 0.25;  // the safe region shrunk by this is where the robot's centre may go
};

// Empty when valid, else what is wrong.
[[nodiscard]] std::string_view validate(const LayoutParams& p) noexcept;

}  // namespace nbvscout::layout
