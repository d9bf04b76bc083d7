add_subdirectory(layout)
add_subdirectory(nbv)
add_subdirectory(explorer)
add_subdirectory(cli)
