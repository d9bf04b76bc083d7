# GoogleTest suites, registered with CTest by label. The tests of the code in
# folder X live in tests/X (tests/hal/serial tests hal/serial, tests/sim/world
# tests sim/world); scripts/check-layers fails on a test folder that names no
# code folder. The top-level folders below are not code folders: they are the
# suites that test several programs together, and the shared fixtures.
#   e2e/      the whole system: nbvscout-sim, -onboard and -nbv as processes
#   browser/  a real headless Chromium on the navigation monitor
#   fuzz/     the libFuzzer targets and the replay of their seeds and crashes
#   scripts/  the project's scripts (scripts/check-layers, the cross runner)
#   config/   the shipped config/ files, across every program that reads them
#   support/  fixtures that more than one folder's suite includes
# A fixture that one folder's suite uses stays in that folder (the suites
# above, and bench/, may include it from there).
add_subdirectory(support)
add_subdirectory(core)
add_subdirectory(yaml_config)
add_subdirectory(hal)
add_subdirectory(onboard)
add_subdirectory(offboard_link)
if(NOT NBVSCOUT_ONBOARD_ONLY)
  # Host side only: not part of the cross builds.
  add_subdirectory(fuzz)
  add_subdirectory(sim)
  add_subdirectory(offboard)
  add_subdirectory(browser)
endif()
if(TARGET nbvscout_nbv_app AND TARGET nbvscout_hil_sim)
  add_subdirectory(config)
endif()
if(TARGET nbvscout-nbv AND TARGET nbvscout-sim AND TARGET nbvscout-onboard)
  add_subdirectory(e2e)
endif()
if(NOT NBVSCOUT_ONBOARD_ONLY)
  add_subdirectory(scripts)  # the project's bash scripts, tested on the host
endif()
