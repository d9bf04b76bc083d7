# The serial port on real ptys (also cross-built for the robot PCs).
nbvscout_test(hal_serial_unit_tests SOURCES serial_port_test.cpp DEPS nbvscout_hal_serial LABELS unit)
# The device locks that keep a second nbvscout-onboard off the robot (the
# UUCP lock file, TIOCEXCL, and hal/can's node-set flock beside them).
nbvscout_test(hal_serial_lock_tests SOURCES device_lock_test.cpp DEPS nbvscout_hal_serial nbvscout_hal_can
  LABELS unit onboard)
