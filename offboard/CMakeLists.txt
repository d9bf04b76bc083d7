add_subdirectory(layout)
add_subdirectory(nbv)
add_subdirectory(cli)
add_subdirectory(monitor)
