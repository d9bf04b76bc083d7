nbvscout_library(nbvscout_sensor_server SOURCES sick_sensor_server.cpp DEPS nbvscout_fit nbvscout_sick)
# Initialisation-time configuration loading (allocates; never in the loop).
nbvscout_library(nbvscout_sick_config SOURCES sick_config.cpp
  DEPS nbvscout_sensor_server nbvscout_sick_driver nbvscout_yaml_config nbvscout::yaml-cpp)
if(NOT NBVSCOUT_ONBOARD_ONLY)
  find_package(CLI11 REQUIRED)
  find_package(nlohmann_json REQUIRED)
  add_executable(nbvscout-sick-stream sick_stream_main.cpp)
  nbvscout_defaults(nbvscout-sick-stream)
  target_link_libraries(nbvscout-sick-stream PRIVATE nbvscout_sick_config nbvscout_hal_os CLI11::CLI11
                        nlohmann_json::nlohmann_json)
endif()
