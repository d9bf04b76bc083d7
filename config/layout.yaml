# Layout model parameters (offboard/layout, `nbvscout layout --config`).
# Units are in the key names: _m metres, _m2 square metres, _rad radians
# (degrees in the comments), counts are plain integers. These values are the
# built-in defaults as well, but for sensing: and robot: (config/sensing.yaml,
# config/robot_geometry.yaml; tests/layout/config_test.cpp checks they agree).
# Every key is optional; unknown keys are errors.

sensing:                       # the paper's sensing model (alpha, r, R, eta)
  file: sensing.yaml           # declared once; the built-in default R is 12 m (the CARMEN logs' LMS cm mode)

local_model:
  free_curve_step_rad: 0.017453292519943295  # 1 deg, polygonisation of arcs and spirals
  min_valid_beams: 10          # fewer valid (or beyond-R) beams: empty safe region
  real_end_jump_m: 0.15        # a polyline end is a real surface end if the next beam is this much farther
  real_end_max_spacing_m: 0.05 # ... and beams there are this close along the surface
  small_object_max_size_m: 0.3
  small_object_min_depth_m: 0.3
  small_object_search_beams: 3
  small_object_join_m: 0.1
  clear_radius_m: 0.2          # nothing nearer the laser (the robot's footprint): f's bound at fov edges that saw nothing

alignment:
  recent_views: 3              # reference: polylines of the last merged views ...
  nearby_views: 10             # ... and of the merged views taken nearest the prior
  min_segment_length_m: 0.1
  max_match_range_m: 15.0
  samples: 40                  # random segment pairs per alignment
  single_segments: 4           # longest local segments also matched alone
  max_hypotheses: 200
  seed: 1
  min_pair_angle_rad: 0.3490658503988659     # 20 deg
  pair_angle_tol_rad: 0.05235987755982989    # 3 deg
  rotation_gate_rad: 0.7853981633974483      # 45 deg from the odometry prior
  translation_gate_m: 1.2
  prior_rotation_sigma_rad: 0.2617993877991494  # 15 deg (odometry turns 10-40 deg wrong in these logs)
  prior_translation_sigma_m: 0.15
  prior_weight_m: 0.2
  keep_hypotheses: 6
  refine_iterations: 8
  point_iterations: 6
  coarse_match_distance_m: 0.2
  match_distance_m: 0.05
  match_angle_rad: 0.08726646259971647       # 5 deg
  min_matched_length_m: 1.0    # reliability thresholds
  min_quality: 0.1             # matched fraction of the usable local length
  max_rms_m: 0.04
  min_along_information_m: 0.001 # parallel case (degenerate direction) below this perpendicular length (a numerical floor), or where the lines fix the translation worse than odometry (prior_translation_sigma_m), a matched metre known to match_distance_m
  endpoint_gate_m: 0.3
  endpoint_sigma_m: 0.03       # one matched real end's sigma along the degenerate direction (odometry's: prior_translation_sigma_m)
  use_endpoints: true
  merge_unreliable: true       # merge unreliable views at the odometry prior (flagged and counted)

merge:
  solid_fuse_tolerance_m: 0.01
  free_fuse_tolerance_m: 0.03
  min_ring_area_m2: 0.0001
  transient_margin_m: 0.15
  transient_min_length_m: 0.3
  small_object_merge_radius_m: 0.25

graph:                         # the pose graph of the merged views (loop closure, optimisation, re-merge)
  enabled: true
  odometry_sigma_m: 0.05       # odometry edge: translation sigma = this + per_m * distance travelled (15 cm per metre, as alignment's prior)
  odometry_sigma_per_m: 0.1
  odometry_sigma_rad: 0.03490658503988659    # 2 deg; rotation sigma = this + per_rad * turn + per_m * distance
  odometry_sigma_rad_per_rad: 0.1
  odometry_sigma_rad_per_m: 0.08726646259971647   # 5 deg per metre
  loop_candidates: 3           # earlier views (not the recent predecessors) a new view is aligned with, at most
  loop_min_overlap_m: 2.0      # polyline the two views share within R of each other's position
  loop_min_travel_m: 0.5       # search again after moving this far ...
  loop_min_turn_rad: 1.0       # ... or turning this far (57 deg)
  loop_min_quality: 0.3        # a loop edge's alignment matches at least this share of its usable length
  loop_drift_sigma_m: 0.03     # loop gate: the drift between two views, sigma floor ...
  loop_drift_sigma_per_m: 0.01 # ... plus this per metre of path between them (m/m)
  loop_drift_sigma_rad: 0.008726646259971648  # 0.5 deg: loop gate, rotation drift floor ...
  loop_drift_sigma_rad_per_m: 0.0017453292519943296  # 0.1 deg/m: ... plus this per metre of path
  loop_gate_chi2: 11.34        # a loop disagreeing with the graph beyond this chi-square (99 %, 3 dof) is left out
  loop_window_m: 1.2           # the loop aligner searches this far around the current estimate
  loop_samples: 40             # random segment pairs per loop alignment
  max_iterations: 50           # Levenberg-Marquardt
  robust_scale: 2.0            # Cauchy scale on every edge, in sigmas

termination:
  max_free_edge_m: 0.5         # complete when no free edge is longer

robot:
  radius_m:                    # F shrunk by this is where the robot's centre may go
    file: robot_geometry.yaml#radius_m

fit:                           # the onboard fitter (onboard/fit/fit_params.hpp)
  epsilon_m: 0.025             # the paper's 2.5 cm bound
  breakpoint_lambda_rad: 0.17453292519943295  # 10 deg
  range_sigma_m: 0.01
  max_gap_beams: 1
  min_cluster_points: 4
  refine_vertices: true
