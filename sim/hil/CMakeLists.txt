# sim/hil: nbvscout-sim, the emulated robot of a hardware-in-the-loop run
# (world + LMS emulator on a pty + wheel drives on CAN, in one process).
nbvscout_library(nbvscout_hil_sim
  SOURCES sim_config.cpp sim_command.cpp hil_simulator.cpp
  DEPS nbvscout_world nbvscout_lms_emulator nbvscout_drive_emulator nbvscout_yaml_config nbvscout::yaml-cpp)
add_executable(nbvscout-sim main.cpp)
nbvscout_defaults(nbvscout-sim)
target_link_libraries(nbvscout-sim PRIVATE nbvscout_hil_sim nbvscout_sick_config nbvscout_base_config
                      CLI11::CLI11 nlohmann_json::nlohmann_json)
# Runs nbvscout-sim as a child process (HIL and end-to-end tests).
nbvscout_library(nbvscout_sim_process SOURCES sim_process.cpp DEPS nlohmann_json::nlohmann_json)
