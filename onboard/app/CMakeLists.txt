# onboard/app: nbvscout-onboard, the robot PC's program: robot.yaml, the one
# real-time loop (OnboardLoop) and what it adds between the parts (sensor
# modes, the 360-degree view, scans to link messages).
nbvscout_library(nbvscout_app
  SOURCES robot_config.cpp sensor_modes.cpp view_360.cpp scan_to_link.cpp event_log.cpp health_log.cpp
          onboard_loop.cpp
  DEPS nbvscout_yaml_config nbvscout_sick_config nbvscout_sick_driver nbvscout_sensor_server nbvscout_base_config nbvscout_base
       nbvscout_hal_can nbvscout_hal_os nbvscout_link_driver nbvscout_link nbvscout_fit_link nbvscout_link_config nbvscout_runtime
       nbvscout_safety nbvscout::sodium)
add_executable(nbvscout-onboard main.cpp)
nbvscout_defaults(nbvscout-onboard)
target_link_libraries(nbvscout-onboard PRIVATE nbvscout_app)
