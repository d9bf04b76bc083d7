# nbvscout-onboard, the robot PC's program: what it runs and how.
# Units are in the key names: seconds (_s), metres (_m), radians (_rad).
#
# sick:, base: and link: each name a section file (relative to this file)
# and may override any of its keys beside `file:`; mappings merge key by key.
# Every section is required, and every key of sensing: (r, R, eta), protective_stop: and runtime:.
sick:
  file: sick.yaml            # the LMS link, the fitter, the sensor server's start mode
base:
  file: base.yaml            # the CAN bus, the two CiA 402 drives, kinematics, limits, follower
  control:
    command_timeout_s: 1.0   # the motion watchdog; must equal link limits.motion_timeout_s
link:
  file: link.yaml            # the radio link: base address, key file, timeouts, command limits
sensing:                     # the sensing model sent with every LocalModel (alpha: each scan's field of view)
  file: sensing.yaml         # r, R, eta: declared once for every program
protective_stop:             # the onboard protective field: robot disc, sensor mount, margin
  file: protective_stop.yaml
runtime:
  tick_period_s: 0.005       # timerfd period; must divide 5, 10, 20 and 100 ms (the schedule's periods)
  sched_fifo: true           # SCHED_FIFO when permitted (CAP_SYS_NICE or RLIMIT_RTPRIO); else a warning
  sched_priority: 80         # 1..99
  mlockall: true             # lock every page when permitted (CAP_IPC_LOCK or RLIMIT_MEMLOCK); else a warning
  cpu: -1                    # pin the loop to this CPU; -1: any
  scan_queue: 8              # scans between the Sick intake and the fit (1..16); a full queue drops and counts
  stop_timeout_s: 2.0        # SIGINT/SIGTERM: longest wait for the base to stand still before exiting
  view_settle_s: 0.2         # 360-degree view: time at rest before each of its four scans
  lock_dir: /run/lock        # lock files of the serial device (UUCP LCK..name) and the CAN node set
