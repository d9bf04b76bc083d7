# World simulator (sim/world): the simulated SICK LMS 2xx, the robot base and
# how floor plans are read. SI units throughout: metres (_m), radians (_rad),
# probabilities in [0, 1]; angles are REP-103 (counter-clockwise).
laser:
  field_of_view_rad: 3.141592653589793   # 180 deg, centred on the sensor's x axis
  min_range_m: 0.0                       # the paper's r: shorter returns are dropped
  max_range_m: 8.0                       # the paper's R (LMS 2xx mm mode reaches 8.18 m)
  range_sigma_m: 0.01                    # Gaussian range noise, standard deviation
  incidence_limit_rad: 1.4835298641951802  # the paper's eta, 85 deg from the wall's normal
  grazing_dropout_probability: 1.0       # beyond eta: chance that a beam returns nothing
  grazing_range_sigma_m: 0.05            # beyond eta: noise of the beams that do return
  seed: 1                                # noise generator seed (runs are reproducible)
robot:
  radius_m: 0.25                         # disc robot (a Nomadic SuperScout is 0.2 m)
  sensor_mount:                          # the laser's pose on the base, robot frame
    x_m: 0.0
    y_m: 0.0
    yaw_rad: 0.0
map:
  houseexpo_resolution_m: 0.01           # raster step for HouseExpo contours (the data set's own)
  index_cell_m: 0.5                      # edge of the ray-casting grid's cells
  despeckle_cells: 0                     # drop free/obstacle blobs of at most this many cells
