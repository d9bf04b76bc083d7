add_subdirectory(carmen)
add_subdirectory(drive_emulator)
