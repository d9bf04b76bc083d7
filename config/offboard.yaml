# nbvscout-nbv, the offboard NBV process (offboard/nbv_app): what it serves,
# how it explores, where it journals and writes. Units are in the key names:
# seconds (_s), metres (_m), metres per second (_m_s), radians (_rad),
# rad/s (_rad_s); counts are plain integers.
#
# link:, layout: and planner: each name a section file (relative to this
# file) and may override any of its keys beside `file:`; mappings merge key
# by key (as config/robot.yaml does for the onboard program).
link:
  file: link.yaml              # listen_host, server_port, key_file, timeouts
  link:
    listen_host: 127.0.0.1     # loopback here; the base's radio address on the real robot
layout:
  file: layout.yaml            # alignment, merging, termination; sensing: is config/sensing.yaml (each LocalModel brings its own r, R, eta too)
planner:
  file: planner.yaml           # the NBV planner: samples, gain, path, termination, exploration.max_views (--max-views overrides)
explorer:                      # offboard/explorer/explorer_params.hpp
  resend_period_s: 0.4         # the remaining path is sent again this often (the robot's watchdog: 1 s)
  arrival_tolerance_m: 0.15    # at the goal when the robot's odometry is this close
  waypoint_pass_m: 0.05        # a waypoint this close is passed and left out of resends; at most half of path clearance_m (a waypoint is a corner: passing it early cuts the corner)
  goal_timeout_s: 30.0         # a goal not reached in this time plus twice its path at cruise_speed_m_s is given up and avoided
  max_failed_in_row: 5         # this many goals given up in a row end the run ("stuck")
  relocalise_window_m: 1.5     # after a robot reboot: a 360 deg view is aligned with no odometry prior within this of the last known pose
  relocalise_min_quality: 0.4  # ... and accepted only if reliable and matching at least this share of its usable length
  relocalise_attempts: 3       # this many relocalisation views failing end the run ("relocalisation failed")
  path_record_m: 0.2           # path_m is journaled each time it grows this much (kept across an NBV restart)
  track_while_driving: true    # continuous mode (5 scans/s): each scan streamed while driving is aligned with the layout (not merged) and moves the estimate and the path's transform
  track_min_quality: 0.3       # ... when reliable and matching at least this share of its usable length, fused with the estimate by their uncertainties:
  track_sigma_m: 0.01          # the estimate's translation sigma at a merged stop (m)
  track_sigma_rad: 0.005       # ... and its heading sigma (rad)
  track_sigma_per_m: 0.02      # odometry's translation sigma grows this much per metre driven (m/m)
  track_sigma_rad_per_m: 0.0175  # ... its heading sigma this much per metre driven (1 deg/m)
  track_sigma_rad_per_rad: 0.02  # ... and this much per radian turned
  track_gate_chi2: 11.34       # an alignment whose innovation's chi-square exceeds this (99 % of 3 dof) is left out: a wrong association
  view_turn_translation_sigma_m: 0.01  # odometry's translation uncertainty between two stops of a 360 deg view (the base turns in place); alignment weighs it in a corridor's axis
  stop_grace_s: 2.0            # kStopped/kFault this long after a path was sent fails the goal
  view_timeout_s: 40.0         # a 360 deg view not finished in this time is asked for again
  view_rate_rad_s: 1.2         # turn rate between the view's scans
  cruise_speed_m_s: 0.5        # sent with each waypoint (the robot clamps it to its limits)
  beam_increment_rad: 0.008726646259971648  # 0.5 deg: bearings at which received polylines are cast
  sensor_mount:                # the laser's pose on the base, robot frame
    file: robot_geometry.yaml#sensor_mount
journal:
  path: /tmp/nbvscout-nbv.journal  # write-ahead log of every LocalModel and session event (--journal overrides)
output:
  dir: /tmp/nbvscout-out       # layout.json, layout.svg, report.json at the end (--out overrides)
  loop_period_s: 0.01          # longest wait for the link in one pass of the loop
monitor:                       # offboard/monitor/monitor_config.hpp (--monitor-port overrides port)
  host: 127.0.0.1
  port: 8080
