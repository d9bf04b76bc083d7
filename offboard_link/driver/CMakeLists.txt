# offboard_link/driver: the link's state machines bound to hal/net's TCP
# sockets (LinkClientDriver on the robot, LinkServerDriver on the base) and
# the link's key file read through hal/fs.
nbvscout_library(nbvscout_link_driver
  SOURCES key_file.cpp link_client_driver.cpp link_server_driver.cpp
  DEPS nbvscout_link nbvscout_net nbvscout_fs nbvscout::sodium)
