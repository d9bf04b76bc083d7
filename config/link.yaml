# The radio link between the robot (TCP client, onboard) and the base (TCP
# server, offboard NBV process); read by offboard_link/link_config.hpp.
# Units are in the key names: seconds (_s), metres per second (_m_s),
# m/s^2 (_m_s2), radians (_rad), rad/s (_rad_s), rad/s^2 (_rad_s2), bytes.
link:
  server_host: 192.168.1.10   # the base's numeric IPv4/IPv6 address (no DNS lookups on the robot)
  server_port: 47800          # TCP port the base listens on
  listen_host: 0.0.0.0        # address the base binds
  # Pre-shared key: 64 hex digits. Relative paths are relative to this file.
  # The programs refuse to start if the file is readable or writable by group
  # or others (chmod 600). Make one with:
  #   (umask 077; head -c 32 /dev/urandom | od -An -tx1 | tr -d ' \n' > link.key)
  key_file: /etc/nbvscout/link.key
  connect_timeout_s: 2.0      # TCP connect must complete within this
  handshake_timeout_s: 2.0    # Hello exchange must complete within this
  rx_timeout_s: 3.0           # no authenticated frame for this long: drop and reconnect
  status_period_s: 0.5        # robot Status (heartbeat, acked by the base)
  backoff_initial_s: 0.1      # reconnect delay, doubling after each failure ...
  backoff_max_s: 2.0          # ... up to this
  # Resend ring: unacknowledged LocalModels kept onboard (<= the compile-time
  # storage, link_config.hpp). 1024 models is 34 s of 30 scans/s; 1 MiB holds
  # about 3000 models of the sizes measured on the CARMEN logs.
  resend_ring_models: 1024
  resend_ring_bytes: 1048576
limits:                       # every received command is clamped to these
  max_speed_m_s: 0.5
  max_accel_m_s2: 0.5
  max_turn_rate_rad_s: 1.5
  max_turn_accel_rad_s2: 1.5
  max_rotate_angle_rad: 6.283185307179586
  max_batch: 100              # scans per batch request
  max_averaging: 250          # LMS mean-value mode, scans per mean
  motion_timeout_s: 1.0       # no valid motion command for this long: the base controller stops
