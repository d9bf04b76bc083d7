add_subdirectory(world)
add_subdirectory(lms_emulator)
add_subdirectory(drive_emulator)
add_subdirectory(hil)
