# The robot's geometry, declared once: world.yaml (and so sim.yaml),
# layout.yaml, planner.yaml and offboard.yaml name this file. REP-103 robot
# frame; units in the key names.
radius_m: 0.25                         # the disc that collides with the walls; F is shrunk by it
sensor_mount:                          # the laser's pose on the base
  x_m: 0.0
  y_m: 0.0
  yaw_rad: 0.0
