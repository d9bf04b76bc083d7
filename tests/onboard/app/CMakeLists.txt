# The onboard program (onboard/app): unit tests of its parts, the loop
# against the real emulators and link (hil), the program itself, its allocation check, and the deadline-timing tests (deadline).
nbvscout_test(onboard_unit_tests
  SOURCES robot_config_test.cpp sensor_modes_test.cpp view_360_test.cpp scan_to_link_test.cpp event_log_test.cpp
  DEPS nbvscout_app
  LABELS unit onboard)
if(NOT TARGET nbvscout_lms_emulator_process)
  return()  # onboard-only (cross) build: the rest needs the emulators
endif()
# --print-config: the real program, no device.
nbvscout_test(onboard_print_config_tests SOURCES print_config_program_test.cpp LABELS onboard)
target_compile_definitions(onboard_print_config_tests PRIVATE NBVSCOUT_ONBOARD="$<TARGET_FILE:nbvscout-onboard>")
add_dependencies(onboard_print_config_tests nbvscout-onboard)
target_include_directories(onboard_print_config_tests PRIVATE ${PROJECT_SOURCE_DIR})  # tests/support
set(onboard_emulators
  NBVSCOUT_LMS_EMULATOR="$<TARGET_FILE:nbvscout-lms-emulator>"
  NBVSCOUT_DRIVE_EMULATOR="$<TARGET_FILE:nbvscout-drive-emulator>"
  NBVSCOUT_ONBOARD="$<TARGET_FILE:nbvscout-onboard>"
  NBVSCOUT_NBV="$<TARGET_FILE:nbvscout-nbv>")
foreach(pair "onboard_system_tests:onboard_system_test.cpp" "onboard_program_tests:onboard_program_test.cpp"
             "onboard_allocation_tests:allocation_test.cpp")
  string(REPLACE ":" ";" pair ${pair})
  list(GET pair 0 t)
  list(GET pair 1 src)
  nbvscout_test(${t} SOURCES ${src}
    DEPS nbvscout_app nbvscout_lms_emulator_process nbvscout_drive_emulator
    LABELS hil onboard TIMEOUT 180)
  target_compile_definitions(${t} PRIVATE ${onboard_emulators})
  add_dependencies(${t} nbvscout-lms-emulator nbvscout-drive-emulator nbvscout-onboard nbvscout-nbv)
endforeach()

# Deadline timing: the fit on every scan of the CARMEN logs, and the loop's
# 50 Hz control cycles under a CPU hog with the emulators streaming.
nbvscout_test(onboard_deadline_tests SOURCES deadline_test.cpp
  DEPS nbvscout_app nbvscout_carmen nbvscout_lms_emulator_process nbvscout_drive_emulator
  LABELS deadline onboard TIMEOUT 180)
target_compile_definitions(onboard_deadline_tests PRIVATE ${onboard_emulators})
add_dependencies(onboard_deadline_tests nbvscout-lms-emulator nbvscout-drive-emulator nbvscout-onboard)
# RUN_SERIAL: the load test pins a CPU hog to the second core for 20 s; other
# timing tests must not share the machine with it.
set(serial_script "${CMAKE_CURRENT_BINARY_DIR}/onboard_deadline_tests_serial.cmake")
file(WRITE "${serial_script}"
     "if(onboard_deadline_tests_TESTS)\n  set_tests_properties(\${onboard_deadline_tests_TESTS} PROPERTIES RUN_SERIAL TRUE)\nendif()\n")
set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES "${serial_script}")
