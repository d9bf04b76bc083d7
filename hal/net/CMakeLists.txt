# hal/net: TCP sockets for the radio link, the only code that touches their
# file descriptors (offboard_link/driver binds the link to them).
nbvscout_library(nbvscout_net
  SOURCES socket_address.cpp tcp_socket.cpp tcp_listener.cpp)
