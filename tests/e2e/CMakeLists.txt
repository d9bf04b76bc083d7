# The whole system, hardware in the loop: nbvscout-sim, nbvscout-onboard and
# nbvscout-nbv as real processes on the real pty, CAN bus and TCP link (e2e),
# and a real headless Chromium on the monitor of such a run (browser).
nbvscout_library(nbvscout_e2e_rig
  SOURCES hil_rig.cpp wall_deviation.cpp
  DEPS nbvscout_world nbvscout_layout nlohmann_json::nlohmann_json)
target_compile_definitions(nbvscout_e2e_rig PRIVATE
  NBVSCOUT_SIM="$<TARGET_FILE:nbvscout-sim>"
  NBVSCOUT_ONBOARD="$<TARGET_FILE:nbvscout-onboard>"
  NBVSCOUT_NBV="$<TARGET_FILE:nbvscout-nbv>"
  NBVSCOUT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(nbvscout_e2e_rig nbvscout-sim nbvscout-onboard nbvscout-nbv)

nbvscout_test(e2e_hil_tests
  SOURCES hil_exploration_test.cpp
  DEPS nbvscout_e2e_rig nbvscout_test_tcp_proxy
  LABELS e2e TIMEOUT 200)
