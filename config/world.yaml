# World simulator (sim/world): the simulated SICK LMS 2xx, the robot base and
# how floor plans are read. SI units throughout: metres (_m), radians (_rad),
# probabilities in [0, 1]; angles are REP-103 (counter-clockwise).
laser:
  file: sensing.yaml                     # fov_rad (centred on the sensor's x axis), r, R, eta: declared once
  range_sigma_m: 0.01                    # Gaussian range noise, standard deviation
  grazing_dropout_probability: 1.0       # beyond eta: chance that a beam returns nothing
  grazing_range_sigma_m: 0.05            # beyond eta: noise of the beams that do return
  seed: 1                                # noise generator seed (runs are reproducible)
robot:
  file: robot_geometry.yaml              # radius_m, sensor_mount: declared once
map:
  houseexpo_resolution_m: 0.01           # raster step for HouseExpo contours (the data set's own)
  index_cell_m: 0.5                      # edge of the ray-casting grid's cells
  despeckle_cells: 0                     # drop free/obstacle blobs of at most this many cells
