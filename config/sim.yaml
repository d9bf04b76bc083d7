# nbvscout-sim (sim/hil): the emulated robot of a hardware-in-the-loop run.
# Units are in every key's suffix: metres (_m), radians (_rad), seconds (_s),
# probabilities and fractions in [0, 1]; encoder counts per motor revolution;
# baud rates in bit/s. Angles are REP-103 (counter-clockwise).
#
# laser, robot, map: the world simulator's, config/world.yaml's (which takes
# the sensing model from config/sensing.yaml and the robot from
# config/robot_geometry.yaml); any of its keys may be overridden here.
file: world.yaml
# The two CiA 402 wheel drives as wired on the simulated robot: the node ids
# and mounting config/base.yaml expects.
drives:
  file: base.yaml#drives                 # left/right node_id and inverted (the rest of base.yaml's drives: is not read)
  slip_left: 0.0                         # fraction of motor travel lost at the wheel
  slip_right: 0.0
  encoder_noise_counts: 0.0              # standard deviation of reported positions, counts
  seed: 1                                # encoder noise seed
# The true geometry of the simulated base: what config/base.yaml says the
# base controller has (override a key here to emulate a miscalibrated robot).
kinematics:
  file: base.yaml#kinematics             # wheel_radius_m, track_width_m, encoder_counts_per_rev, gear_ratio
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
