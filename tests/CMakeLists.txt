add_subdirectory(sick)
add_subdirectory(fit)
