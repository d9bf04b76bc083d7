# onboard/base: the differential-drive base over CANopen (pure), the loop
# that connects it to a hal::CanBus, and the YAML loader used at start-up.
nbvscout_library(nbvscout_base SOURCES drive_channel.cpp path_follower.cpp base_controller.cpp
  DEPS nbvscout_core nbvscout_canopen)
add_library(nbvscout_base_loop INTERFACE)
target_link_libraries(nbvscout_base_loop INTERFACE nbvscout_base nbvscout_hal_can)
nbvscout_library(nbvscout_base_config SOURCES base_config_loader.cpp DEPS nbvscout_base nbvscout_yaml_config nbvscout::yaml-cpp)
