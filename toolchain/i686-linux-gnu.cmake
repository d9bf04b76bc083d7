# Cross build for a Pentium-class robot PC (32-bit x86, like the seed
# system's Pentium 233 MMX): Debian's g++-i686-linux-gnu. Target libraries
# come from Debian's i386 packages (e.g. libserial1:i386) with the host's
# headers; see scripts/cross-test. NBVSCOUT_CROSS_RUNNER (scripts/cross-test
# probes it with scripts/lib/cross-runner) is "native" where the kernel runs
# 32-bit binaries and "qemu" where it does not: then every test, including
# gtest_discover_tests, runs under qemu-i386-static, and
# NBVSCOUT_UNDER_QEMU_USER lets the one test that needs a 500000 baud tty skip
# with its reason (qemu-user cannot set rates above 460800).
set(CMAKE_SYSTEM_NAME Linux)
set(CMAKE_SYSTEM_PROCESSOR i686)
set(CMAKE_C_COMPILER i686-linux-gnu-gcc)
set(CMAKE_CXX_COMPILER i686-linux-gnu-g++)
set(CMAKE_FIND_ROOT_PATH /usr/i686-linux-gnu /usr/lib/i386-linux-gnu)
set(CMAKE_FIND_ROOT_PATH_MODE_PROGRAM NEVER)
set(CMAKE_FIND_ROOT_PATH_MODE_LIBRARY ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_INCLUDE BOTH)
set(CMAKE_FIND_ROOT_PATH_MODE_PACKAGE ONLY)
# Pentium-class: no SSE2 assumed beyond what i686 guarantees.
set(CMAKE_CXX_FLAGS_INIT "-march=i686")
set(NBVSCOUT_TARGET_LIBDIR /usr/lib/i386-linux-gnu)
if(NBVSCOUT_CROSS_RUNNER STREQUAL "qemu")
  set(CMAKE_CROSSCOMPILING_EMULATOR env NBVSCOUT_UNDER_QEMU_USER=1 qemu-i386-static)
endif()
