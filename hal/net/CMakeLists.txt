# hal/net: TCP sockets for the radio link, the only code that touches their
# file descriptors, and the link's key file.
nbvscout_library(nbvscout_net
  SOURCES socket_address.cpp tcp_socket.cpp tcp_listener.cpp key_file.cpp
          link_client_driver.cpp link_server_driver.cpp
  DEPS nbvscout_link)
