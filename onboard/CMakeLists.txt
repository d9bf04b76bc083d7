add_subdirectory(sick)
add_subdirectory(fit)
add_subdirectory(canopen)
add_subdirectory(base)
