find_package(PkgConfig REQUIRED)
pkg_check_modules(LIBSERIAL REQUIRED IMPORTED_TARGET libserial)
nbvscout_library(nbvscout_hal_serial SOURCES serial_port.cpp pty_device.cpp
  DEPS PkgConfig::LIBSERIAL util)
