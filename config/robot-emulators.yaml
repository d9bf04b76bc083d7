# nbvscout-onboard on a development machine, against the emulators (README,
# "Onboard program"): the LMS emulator's pty link /tmp/lms0 (sick.yaml's
# device), the drive emulator on the virtual CAN bus "nbvscout", and a link
# peer on 127.0.0.1 with a key file made for the run.
# Units are in the key names: seconds (_s), metres (_m), radians (_rad).
# robot.yaml's sections, with these overrides (mappings merge key by key).
file: robot.yaml
base:
  can:
    backend: virtual         # no kernel CAN needed
    interface: nbvscout      # the virtual bus name the drive emulator joins
link:
  link:
    server_host: 127.0.0.1
    key_file: /tmp/nbvscout-link.key  # chmod 600 (see README)
runtime:
  sched_fifo: false          # a shared development machine: no real-time priority
  sched_priority: 50
  mlockall: false
