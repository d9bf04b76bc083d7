# Onboard code alone (also cross-built for the robot PCs).
nbvscout_test(test_base
  SOURCES kinematics_odometry_test.cpp path_follower_test.cpp drive_channel_test.cpp
          base_config_loader_test.cpp
  DEPS nbvscout_base nbvscout_base_config)
if(NOT TARGET nbvscout_drive_emulator)
  return()  # onboard-only build: the rest needs the drive emulator
endif()
nbvscout_test(test_base_with_emulator SOURCES controller_sim_test.cpp
  DEPS nbvscout_base nbvscout_base_config nbvscout_drive_emulator)

# The base controller against the drive emulator in real time: on the
# virtual bus here (label unit), on SocketCAN vcan0 inside the VM.
nbvscout_test(test_base_system_virtual SOURCES base_system_test.cpp
  DEPS nbvscout_base_loop nbvscout_drive_emulator LABELS unit realtime TIMEOUT 120)
add_executable(test_base_system_socketcan base_system_test.cpp)
nbvscout_defaults(test_base_system_socketcan)
target_compile_definitions(test_base_system_socketcan PRIVATE NBVSCOUT_SYSTEM_TEST_SOCKETCAN=1)
target_link_libraries(test_base_system_socketcan PRIVATE nbvscout_base_loop nbvscout_drive_emulator
  GTest::gtest GTest::gtest_main)

# canvm: the SocketCAN binaries (hal/can's test_socket_can_bus and the one
# above), run against the real Linux CAN stack in a qemu VM
# (scripts/canvm/run-canvm). The kernel and initramfs are cached under the
# build tree.
add_executable(nbvscout-vcan-up ${PROJECT_SOURCE_DIR}/scripts/canvm/vcan_up.cpp)
nbvscout_defaults(nbvscout-vcan-up)
add_test(NAME canvm
  COMMAND ${PROJECT_SOURCE_DIR}/scripts/canvm/run-canvm ${CMAKE_BINARY_DIR}/canvm
          $<TARGET_FILE:nbvscout-vcan-up> $<TARGET_FILE:test_socket_can_bus>
          $<TARGET_FILE:test_base_system_socketcan>)
# RUN_SERIAL: the VM's two TCG vCPUs would otherwise share the two cores with the
# other real-time tests and stretch every deadline.
set_tests_properties(canvm PROPERTIES LABELS canvm TIMEOUT 300 RUN_SERIAL TRUE)
