# `nbvscout`, the offline inspection and benchmark command. It is a tool, not
# the offboard planning process: it links the onboard fitter to reproduce on a
# desk exactly what the robot sends.
nbvscout_library(nbvscout_cli_commands SOURCES fit_command.cpp layout_command.cpp carmen_odometry.cpp
  same_file_guard.cpp
  DEPS nbvscout_fit nbvscout_fit_link nbvscout_carmen nbvscout_layout nbvscout_nbv nbvscout_explorer CLI11::CLI11 nlohmann_json::nlohmann_json)
add_executable(nbvscout main.cpp)
nbvscout_defaults(nbvscout)
target_link_libraries(nbvscout PRIVATE nbvscout_cli_commands)
