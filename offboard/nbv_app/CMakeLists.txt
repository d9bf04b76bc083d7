# nbvscout-nbv, the offboard NBV process: the link, the journal, the
# exploration session, the monitor and the outputs (offboard only: spdlog).
find_package(spdlog REQUIRED)
nbvscout_library(nbvscout_nbv_app
  SOURCES offboard_config.cpp nbv_process.cpp
  DEPS nbvscout_explorer nbvscout_journal nbvscout_monitor nbvscout_link_config nbvscout_link_driver nbvscout_hal_os
       spdlog::spdlog nbvscout_yaml_config nbvscout::yaml-cpp nlohmann_json::nlohmann_json)
add_executable(nbvscout-nbv main.cpp)
nbvscout_defaults(nbvscout-nbv)
target_link_libraries(nbvscout-nbv PRIVATE nbvscout_nbv_app CLI11::CLI11)
