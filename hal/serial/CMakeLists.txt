nbvscout_library(nbvscout_hal_serial SOURCES serial_port.cpp pty_device.cpp uucp_lock.cpp
  DEPS nbvscout::libserial util)
