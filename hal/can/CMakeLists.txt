# hal/can: SocketCAN (CAN_RAW) and the virtual bus with the same contract, and
# the lock file of a CAN interface and node set.
nbvscout_library(nbvscout_hal_can SOURCES socket_can_bus.cpp virtual_can_bus.cpp can_node_lock.cpp
  DEPS nbvscout_core)
