add_subdirectory(carmen)
add_subdirectory(lms_emulator)
