# The onboard protective stop (onboard/safety/protective_field.hpp): every
# scan is checked against the robot's disc swept along its commanded motion
# for L = v^2 / (2 a) + v * latency + margin_m, a the controlled stop's
# deceleration (base.yaml limits.max_linear_accel_mps2), latency one scan
# period + the telegram's wire time + one intake tick + one control cycle.
# A return inside it brings the base to rest. Units in the key names (m).
robot:
  file: robot_geometry.yaml   # the disc's radius and the laser's mount: declared once
margin_m: 0.05                # clearance kept at rest beyond the stopping distance (m), >= 0
