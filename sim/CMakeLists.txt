add_subdirectory(carmen)
add_subdirectory(world)
