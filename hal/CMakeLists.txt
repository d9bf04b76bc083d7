# hal/ owns devices and file descriptors (serial, CAN, sockets) and nothing else.
add_library(nbvscout_hal INTERFACE)
