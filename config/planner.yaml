# Next-best-view planner (offboard/nbv) and the exploration benchmark
# (`nbvscout-bench-explore --planner-config`). Units are in the key names:
# _m metres, _rad radians (degrees in the comments), _per_m 1/metre; counts
# are plain integers. These values are the built-in defaults as well
# (tests/offboard/nbv/planner_config_test.cpp checks they agree). Every key is
# optional; unknown keys are errors.

strategy: nbv                   # the next position's planner: nbv, or a frontier baseline (nearest-frontier, explore-lite)

sensing:                        # the planner's model of the sensor (r, R, eta); a 360 deg view
  file: sensing.yaml            # declared once (its fov_rad is not used: a view is 360 deg)

candidates:
  samples: 200                  # random positions drawn in F shrunk by the robot radius
  seed: 1                       # sampler seed (a run is deterministic for a seed)
  rays: 72                      # equally spaced rays of the new-space and overlap estimates (5 deg)
  min_overlap_m: 1.0            # solid edges visible from q must exceed this for alignment
  overlap_range_m: 8.0          # ... counting the views' polylines up to this range (at least R): the laser's physical range, to which the robot fits them (LMS 2xx mm mode: 8.18 m)
  wall_gap_m: 0.2               # gaps between the views' polylines narrower than this stop the new-space rays (walls' fitted ends fall short of the corners they meet at)
  refine_rays: 720              # the best candidates are estimated again with this many rays (0.5 deg, the laser's beam spacing; 0: not) ...
  refine_top: 10                # ... this many, by goodness, before one is chosen: a coarse ray through a crack no longer wins
  min_gain_m: 0.5               # a candidate must see at least this much new space (sum of ray lengths)
  min_gain_m2: 1.0              # ... and this much new area (m^2); when every view that passes the other filters adds less, the free edges left close as negligible-gain
  lambda_per_m: 0.2             # goodness = gain * exp(-lambda * path length): 5 m more path must promise e = 2.7 times the area (0.1 drove the office runs back and forth: 104-154 m against 73-110 m at 0.2, 16 of 16 complete)
  revisit_radius_m: 0.3         # samples this close to a past sensing position or a failed goal are dropped

path:
  robot_radius_m:               # F is shrunk by this for the robot's centre
    file: robot_geometry.yaml#radius_m
  clearance_m: 0.1              # samples and graph vertices keep this much more from F's boundary (paths half of it); nbvscout-nbv and the benchmark alike (0.2 closed 0.8 m doors to the goal region: 3 of 8 office runs complete, against 6 of 8)
  simplify_m: 0.02              # shrunk F's vertices closer than this to a chord are dropped

termination:
  max_free_edge_m: 0.5          # complete when no free edge of F is longer

frontier:                       # the baselines' frontiers (chains of free edges)
  min_length_m: 0.5             # shorter frontiers are ignored (same as termination)
  potential_scale: 3.0          # explore-lite: cost = potential_scale * distance - gain_scale * size
  gain_scale: 1.0
  blacklist_radius_m: 0.3       # a frontier goal this close to a past sensing position is not chosen again

exploration:                    # the NBV process (offboard.yaml) and nbvscout-bench-explore
  max_views: 200                # 360 deg views before the run gives up: a building's budget (the shared frieburg plan, 100 m x 90 m, takes 104-121 at the default sensor)
  beams: 361                    # nbvscout-bench-explore: beams of the simulated robot's 180 deg scan (0.5 deg)
