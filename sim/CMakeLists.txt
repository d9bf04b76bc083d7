add_subdirectory(carmen)
