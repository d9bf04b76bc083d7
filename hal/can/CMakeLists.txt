# hal/can: SocketCAN (CAN_RAW) and the virtual bus with the same contract.
nbvscout_library(nbvscout_hal_can SOURCES socket_can_bus.cpp virtual_can_bus.cpp
  DEPS nbvscout_canopen)
