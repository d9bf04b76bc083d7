# The whole system, hardware in the loop: nbvscout-sim, nbvscout-onboard and
# nbvscout-nbv as real processes on the real pty, CAN bus and TCP link (e2e),
# and a real headless Chromium on the monitor of such a run (browser).
nbvscout_library(nbvscout_e2e_rig
  SOURCES hil_rig.cpp
  DEPS nbvscout_world nbvscout_layout nbvscout_eval nbvscout_nbv_app nbvscout_explore_bench nlohmann_json::nlohmann_json)
target_compile_definitions(nbvscout_e2e_rig PRIVATE
  NBVSCOUT_SIM="$<TARGET_FILE:nbvscout-sim>"
  NBVSCOUT_ONBOARD="$<TARGET_FILE:nbvscout-onboard>"
  NBVSCOUT_NBV="$<TARGET_FILE:nbvscout-nbv>"
  NBVSCOUT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(nbvscout_e2e_rig nbvscout-sim nbvscout-onboard nbvscout-nbv)

nbvscout_test(e2e_hil_tests
  SOURCES hil_exploration_test.cpp
  DEPS nbvscout_e2e_rig nbvscout_test_tcp_proxy
  LABELS e2e TIMEOUT 320)

# The benchmark and the HIL run choose the same sensing positions (issue 16).
nbvscout_test(e2e_bench_agreement_tests
  SOURCES hil_bench_agreement_test.cpp
  DEPS nbvscout_e2e_rig nbvscout_explore_bench
  LABELS e2e TIMEOUT 260)

nbvscout_test(e2e_protective_stop_tests
  SOURCES hil_protective_stop_test.cpp
  DEPS nbvscout_e2e_rig nbvscout_link_driver
  LABELS hil e2e TIMEOUT 120)

if(TARGET nbvscout_webdriver_client)
  find_package(PkgConfig REQUIRED)
  pkg_check_modules(E2E_HTTPLIB REQUIRED IMPORTED_TARGET cpp-httplib)
  nbvscout_test(e2e_browser_tests
    SOURCES system_browser_test.cpp
    DEPS nbvscout_e2e_rig nbvscout_webdriver_client PkgConfig::E2E_HTTPLIB
    LABELS e2e browser TIMEOUT 150)
  target_compile_definitions(e2e_browser_tests PRIVATE NBVSCOUT_BROWSER_OUT_DIR="${CMAKE_CURRENT_BINARY_DIR}")
endif()

