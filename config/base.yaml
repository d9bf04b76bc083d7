# The robot base: two CiA 402 wheel drives (CANopen, profile velocity mode)
# on one CAN bus. Units are in every key's suffix: m, s, rad, Hz; mps = m/s,
# mps2 = m/s^2, radps = rad/s, radps2 = rad/s^2. Encoder counts are at the
# motor shaft; drive velocities on the bus are counts/s.
can:
  backend: socketcan        # socketcan (Linux CAN_RAW) or virtual (Unix datagram bus, no kernel CAN)
  interface: can0           # SocketCAN interface name, or the virtual bus name
drives:
  left:
    node_id: 1              # CANopen node id, 1..127
    inverted: false         # true if positive motor rotation drives this wheel backward
  right:
    node_id: 2
    inverted: true          # mounted mirrored
  master_node_id: 127       # the base controller's own heartbeat id (0x700 + id), sent every loop period
  master_heartbeat_timeout_s: 0.1  # drives stop themselves when it is missing this long (0x1016:01); 0: off
  heartbeat_period_s: 0.015 # written to each drive's 0x1017 (ms on the wire); 3 periods + one loop
                            # period (65 ms) leaves margin for the 100 ms stop after a loss
  heartbeat_loss_periods: 3 # a heartbeat missing this many periods: quick stop
  sdo_timeout_s: 0.1
  sdo_retries: 3
  boot_timeout_s: 1.0       # wait for boot-up / operational after an NMT command
  boot_retries: 3
  quick_stop_decel_mps2: 3.0  # drives' quick stop deceleration (0x6085), at the wheel rim
  profile_accel_mps2: 5.0     # drives' own ramp (0x6083/0x6084); the loop's limits below are lower
kinematics:
  wheel_radius_m: 0.1
  track_width_m: 0.4
  encoder_counts_per_rev: 4096  # counts per motor revolution, quadrature included
  gear_ratio: 20.0              # motor revolutions per wheel revolution
limits:
  max_linear_speed_mps: 0.5
  max_angular_speed_radps: 1.5
  max_linear_accel_mps2: 1.0
  max_angular_accel_radps2: 3.0
  max_wheel_speed_mps: 0.6
control:
  loop_rate_hz: 50
  command_timeout_s: 0.5    # no motion command or keep-alive for this long: controlled stop
  nodata_periods: 5         # loop periods without process data from a drive: controlled stop
follower:
  cruise_speed_mps: 0.5     # m/s: the cap on each waypoint's speed (the planner sends its own, the link clamps it)
  rotate_speed_radps: 1.5   # rad/s: rotations in place (the view's four quarter turns)
  position_tolerance_m: 0.01
  heading_tolerance_rad: 0.01
  heading_gain_per_s: 3.0
  cross_track_gain_per_m2: 4.0   # w correction = gain * v * cross-track error
  realign_threshold_rad: 0.35
