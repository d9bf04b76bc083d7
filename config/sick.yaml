# The SICK LMS 2xx link and the Sick sensor server.
# Units: seconds (s), metres (m), degrees (deg), bits per second (baud).
sick:
  device: /tmp/lms0            # serial device path; /tmp/lms0 is the emulator's --link
  baud: 500000                 # streaming rate (baud): 9600, 38400 or 500000
  probe_bauds: [9600, 500000, 38400]  # rates tried at start-up, in order (baud)
  angle_deg: 180               # field of view (deg): 180 or 100
  resolution_deg: 0.5          # beam spacing (deg): 0.5 or 1 (0.25 with 100 deg)
  reply_timeout_s: 0.15        # wait for a reply, plus twice its wire time (s)
  config_write_timeout_s: 3.0  # wait for 0x77 (EEPROM write) (s)
  max_retries: 2               # resends after a NAK or a time-out
  baud_settle_s: 0.03          # wait after 0xA0 before switching the port (s)
  reopen_interval_s: 0.25      # retry period to reopen a vanished device (s)
  nodata_periods: 3            # scan periods without a valid telegram -> NoData
  nodata_restart_s: 0.5        # further silence in NoData -> restart the sequence (s)
  fault_retry_s: 5.0           # wait in Fault before retrying (s)
  frame_gap_s: 0.02            # silence that abandons a partial telegram (s)
fit:
  epsilon_m: 0.025             # polyline error bound (m), the paper's 2.5 cm
  range_sigma_m: 0.01          # range noise of the LMS (m)
  min_cluster_points: 4        # smaller clusters are dropped
server:
  fit_polylines: true          # fit each scan handed out
  mode: continuous             # continuous | rate:1 | rate:5 | rate:30 | batch:N | mean:N
  rate_tolerance_s: 0.003      # read-stamp jitter a speed mode absorbs (s)
