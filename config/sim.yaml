# nbvscout-sim (sim/hil): the emulated robot of a hardware-in-the-loop run.
# Units are in every key's suffix: metres (_m), radians (_rad), seconds (_s),
# probabilities and fractions in [0, 1]; encoder counts per motor revolution;
# baud rates in bit/s. Angles are REP-103 (counter-clockwise).
#
# laser, robot, map: the world simulator's keys, as in config/world.yaml.
laser:
  field_of_view_rad: 3.141592653589793   # the LMS's 180 deg, centred on the sensor's x axis
  min_range_m: 0.0                       # the paper's r: shorter returns are dropped
  max_range_m: 8.0                       # the paper's R (LMS 2xx mm mode reaches 8.18 m)
  range_sigma_m: 0.01                    # Gaussian range noise, standard deviation
  incidence_limit_rad: 1.4835298641951802  # the paper's eta, 85 deg from the wall's normal
  grazing_dropout_probability: 1.0       # beyond eta: chance that a beam returns nothing
  grazing_range_sigma_m: 0.05            # beyond eta: noise of the beams that do return
  seed: 1                                # noise generator seed
robot:
  radius_m: 0.25                         # the robot disc that collides with the walls
  sensor_mount:                          # the laser's pose on the base, robot frame
    x_m: 0.0
    y_m: 0.0
    yaw_rad: 0.0
map:
  houseexpo_resolution_m: 0.01           # raster step for HouseExpo contours
  index_cell_m: 0.5                      # edge of the ray-casting grid's cells
  despeckle_cells: 0                     # drop free/obstacle blobs of at most this many cells
# The two CiA 402 wheel drives as wired on the simulated robot: the node ids
# and mounting config/base.yaml expects.
drives:
  left:
    node_id: 1
    inverted: false
  right:
    node_id: 2
    inverted: true                       # mounted mirrored
  slip_left: 0.0                         # fraction of motor travel lost at the wheel
  slip_right: 0.0
  encoder_noise_counts: 0.0              # standard deviation of reported positions, counts
  seed: 1                                # encoder noise seed
# The true geometry of the simulated base. config/base.yaml holds what the
# base controller believes; the shipped values agree (different values
# emulate a miscalibrated robot).
kinematics:
  wheel_radius_m: 0.1
  track_width_m: 0.4
  encoder_counts_per_rev: 4096           # counts per motor revolution, quadrature included
  gear_ratio: 20.0                       # motor revolutions per wheel revolution
# The emulated LMS 200.
lms:
  power_on_baud: 9600                    # rate at power-on (9600, 38400 or 500000 baud)
  eeprom_write_s: 0.1                    # time to answer a 0x77 configuration write
  replug_after_s: 0.3                    # an unplugged sensor is away this long
# The onboard program's config files (relative to this file): the LMS pty is
# linked at sick.yaml's sick.device, the drives join base.yaml's CAN bus.
onboard:
  sick_config: sick.yaml
  base_config: base.yaml
periods:
  report_s: 0.1                          # one ground-truth state line on stdout this often
  drive_step_s: 0.001                    # the drives' bus is serviced at least this often
