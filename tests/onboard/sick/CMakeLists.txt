# The LMS 2xx protocol and start-up session (pure; also cross-built for the
# robot PCs), the session against the emulated device, and the LMS driver
# against nbvscout-lms-emulator on a real pty (hil).
nbvscout_test(sick_protocol_test
  SOURCES crc_telegram_test.cpp framer_test.cpp measured_values_test.cpp lms_layouts_test.cpp lms_session_test.cpp
  DEPS nbvscout_sick)
if(TARGET nbvscout_carmen)
  nbvscout_test(sick_recorded_stream_test SOURCES recorded_stream_test.cpp
    DEPS nbvscout_sick nbvscout_carmen LABELS data)
endif()
if(NOT TARGET nbvscout_lms_emulator)
  return()  # onboard-only build: the rest needs the emulator
endif()
nbvscout_test(sick_session_emulator_tests
  SOURCES session_meets_device_test.cpp
  DEPS nbvscout_sick nbvscout_sick_driver nbvscout_lms_emulator
  LABELS unit)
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
