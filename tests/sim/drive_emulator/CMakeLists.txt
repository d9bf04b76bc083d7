# The emulated CiA 402 drive, and nbvscout-drive-emulator as a separate
# process on the virtual bus against the real base controller.
nbvscout_test(drive_emulator_unit_tests SOURCES emulated_drive_test.cpp
  DEPS nbvscout_base nbvscout_base_config nbvscout_drive_emulator)
nbvscout_test(test_drive_emulator_process SOURCES drive_emulator_process_test.cpp
  DEPS nbvscout_base_loop LABELS unit realtime TIMEOUT 120)
target_compile_definitions(test_drive_emulator_process PRIVATE
  NBVSCOUT_DRIVE_EMULATOR="$<TARGET_FILE:nbvscout-drive-emulator>")
add_dependencies(test_drive_emulator_process nbvscout-drive-emulator)
