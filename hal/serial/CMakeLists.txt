nbvscout_library(nbvscout_hal_serial SOURCES serial_port.cpp pty_device.cpp
  DEPS nbvscout::libserial util)
