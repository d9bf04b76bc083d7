add_subdirectory(sick)
add_subdirectory(fit)
add_subdirectory(layout)
