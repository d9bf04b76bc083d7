# hal/ owns devices and file descriptors (serial, CAN, sockets, files) and nothing
# else; each device class is a subfolder with its own library.
add_subdirectory(serial)
add_subdirectory(can)
add_subdirectory(net)
add_subdirectory(os)
add_subdirectory(fs)
