# The sensing model of the robot's one laser, the SICK LMS 2xx (the paper's
# alpha, r, R, eta), declared once: robot.yaml, robot-emulators.yaml,
# layout.yaml (and so offboard.yaml), planner.yaml, world.yaml (and so
# sim.yaml) all name this file (`file: sensing.yaml`), so the onboard
# program, the NBV process, the simulator, bench-explore, the HIL tests and
# the demo cannot run on different values. Units in the key names.
fov_rad: 3.141592653589793             # alpha, 180 deg: the LMS 2xx's widest scan (sick.yaml angle_deg)
min_range_m: 0.0                       # r: shorter returns are dropped
max_range_m: 8.0                       # R: the LMS 2xx in mm mode reaches 8.18 m
max_incidence_rad: 1.0471975511965976  # eta, 60 deg from the wall's normal: the most grazing return trusted (the paper's value, observed unreliable above it)
