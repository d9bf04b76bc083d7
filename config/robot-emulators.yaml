# nbvscout-onboard on a development machine, against the emulators (README,
# "Onboard program"): the LMS emulator's pty link /tmp/lms0 (sick.yaml's
# device), the drive emulator on the virtual CAN bus "nbvscout", and a link
# peer on 127.0.0.1 with a key file made for the run.
# Units are in the key names: seconds (_s), metres (_m), radians (_rad).
sick:
  file: sick.yaml
base:
  file: base.yaml
  can:
    backend: virtual         # no kernel CAN needed
    interface: nbvscout      # the virtual bus name the drive emulator joins
  control:
    command_timeout_s: 1.0   # the motion watchdog; must equal link limits.motion_timeout_s
link:
  file: link.yaml
  link:
    server_host: 127.0.0.1
    key_file: /tmp/nbvscout-link.key  # chmod 600 (see README)
sensing:
  min_range_m: 0.0
  max_range_m: 8.0
  max_incidence_rad: 1.0471975511965976
runtime:
  tick_period_s: 0.005
  sched_fifo: false          # a shared development machine: no real-time priority
  sched_priority: 50
  mlockall: false
  cpu: -1
  scan_queue: 8
  stop_timeout_s: 2.0
  view_settle_s: 0.2
  lock_dir: /run/lock
