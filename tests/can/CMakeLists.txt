nbvscout_test(test_virtual_can_bus SOURCES virtual_can_bus_test.cpp DEPS nbvscout_hal_can)
# Runs for real inside the canvm VM; on a kernel without CAN its contract
# tests skip with the reason and only the configuration checks run.
nbvscout_test(test_socket_can_bus SOURCES socket_can_bus_test.cpp DEPS nbvscout_hal_can)
if(NOT TARGET nbvscout_drive_emulator)
  return()  # onboard-only build: the rest needs the drive emulator
endif()

# The base controller against the drive emulator in real time: on the
# virtual bus here (label unit), on SocketCAN vcan0 inside the VM.
nbvscout_test(test_base_system_virtual SOURCES base_system_test.cpp
  DEPS nbvscout_base_loop nbvscout_drive_emulator LABELS unit realtime TIMEOUT 120)
add_executable(test_base_system_socketcan base_system_test.cpp)
nbvscout_defaults(test_base_system_socketcan)
target_compile_definitions(test_base_system_socketcan PRIVATE NBVSCOUT_SYSTEM_TEST_SOCKETCAN=1)
target_link_libraries(test_base_system_socketcan PRIVATE nbvscout_base_loop nbvscout_drive_emulator
  GTest::gtest GTest::gtest_main)

# canvm: the SocketCAN binaries above, run against the real Linux CAN stack
# in a qemu VM (scripts/canvm/run-canvm). The kernel and initramfs are cached
# under the build tree.
add_executable(nbvscout-vcan-up ${PROJECT_SOURCE_DIR}/scripts/canvm/vcan_up.cpp)
nbvscout_defaults(nbvscout-vcan-up)
add_test(NAME canvm
  COMMAND ${PROJECT_SOURCE_DIR}/scripts/canvm/run-canvm ${CMAKE_BINARY_DIR}/canvm
          $<TARGET_FILE:nbvscout-vcan-up> $<TARGET_FILE:test_socket_can_bus>
          $<TARGET_FILE:test_base_system_socketcan>)
# RUN_SERIAL: the VM's two TCG vCPUs would otherwise share the two cores with the
# other real-time tests and stretch every deadline.
set_tests_properties(canvm PROPERTIES LABELS canvm TIMEOUT 300 RUN_SERIAL TRUE)

nbvscout_test(test_drive_emulator_process SOURCES drive_emulator_process_test.cpp
  DEPS nbvscout_base_loop LABELS unit realtime TIMEOUT 120)
target_compile_definitions(test_drive_emulator_process PRIVATE
  NBVSCOUT_DRIVE_EMULATOR="$<TARGET_FILE:nbvscout-drive-emulator>")
add_dependencies(test_drive_emulator_process nbvscout-drive-emulator)
