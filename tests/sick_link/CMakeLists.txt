# Onboard code alone (also cross-built for the robot PCs).
nbvscout_test(sick_link_unit_tests
  SOURCES lms_session_test.cpp sensor_server_test.cpp sick_config_test.cpp serial_port_test.cpp
  DEPS nbvscout_sick nbvscout_sensor_server nbvscout_sick_config nbvscout_hal_serial
  LABELS unit)
if(NOT TARGET nbvscout_lms_emulator)
  return()  # onboard-only build: the rest needs the emulator
endif()
nbvscout_test(sick_link_emulator_tests
  SOURCES lms_device_test.cpp session_meets_device_test.cpp
  DEPS nbvscout_sick nbvscout_sick_driver nbvscout_lms_emulator
  LABELS unit)
nbvscout_test(sick_link_data_tests
  SOURCES scan_source_test.cpp
  DEPS nbvscout_lms_emulator
  LABELS data)
foreach(hil sick_link_hil_tests sick_link_allocation_tests)
  if(hil STREQUAL sick_link_hil_tests)
    set(src hil_test.cpp)
  else()
    set(src allocation_test.cpp)
  endif()
  nbvscout_test(${hil}
    SOURCES ${src}
    DEPS nbvscout_sick_driver nbvscout_sensor_server nbvscout_lms_emulator nbvscout_lms_emulator_process
    LABELS hil TIMEOUT 120)
  target_compile_definitions(${hil} PRIVATE NBVSCOUT_LMS_EMULATOR="$<TARGET_FILE:nbvscout-lms-emulator>")
  add_dependencies(${hil} nbvscout-lms-emulator)
endforeach()
target_link_libraries(sick_link_allocation_tests PRIVATE nbvscout_test_heap_counter)
