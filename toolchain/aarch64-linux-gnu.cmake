# Cross build for a modern 64-bit ARM robot PC: Debian's
# g++-aarch64-linux-gnu. Target libraries come from Debian's arm64 packages
# (e.g. libserial1:arm64) with the host's headers; the tests run under
# qemu-aarch64-static -L /usr/aarch64-linux-gnu (see scripts/cross-test).
set(CMAKE_SYSTEM_NAME Linux)
set(CMAKE_SYSTEM_PROCESSOR aarch64)
set(CMAKE_C_COMPILER aarch64-linux-gnu-gcc)
set(CMAKE_CXX_COMPILER aarch64-linux-gnu-g++)
set(CMAKE_FIND_ROOT_PATH /usr/aarch64-linux-gnu /usr/lib/aarch64-linux-gnu)
set(CMAKE_FIND_ROOT_PATH_MODE_PROGRAM NEVER)
set(CMAKE_FIND_ROOT_PATH_MODE_LIBRARY ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_INCLUDE BOTH)
set(CMAKE_FIND_ROOT_PATH_MODE_PACKAGE ONLY)
# NBVSCOUT_UNDER_QEMU_USER lets the one test that needs a 500000 baud tty skip
# with its reason: qemu-user cannot set that rate.
# NBVSCOUT_CROSS_RUNNER "native" (probed by scripts/lib/cross-runner) is an
# aarch64 host, where the tests run directly.
if(NOT NBVSCOUT_CROSS_RUNNER STREQUAL "native")
  set(CMAKE_CROSSCOMPILING_EMULATOR env NBVSCOUT_UNDER_QEMU_USER=1 qemu-aarch64-static -L /usr/aarch64-linux-gnu)
endif()
set(NBVSCOUT_TARGET_LIBDIR /usr/lib/aarch64-linux-gnu)
