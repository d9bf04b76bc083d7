add_subdirectory(sick)
add_subdirectory(fit)
add_subdirectory(link)
add_subdirectory(fuzz)
