add_subdirectory(sick)
add_subdirectory(fit)
add_subdirectory(world)
add_subdirectory(sick_link)
