# sim/explore_bench: nbvscout-bench-explore, the exploration benchmark run
# through the NBV process's ExplorationSession and a simulated robot (the
# onboard view, path follower and fitter on the world simulator), stepped in
# simulated time with no real-time pacing.
nbvscout_library(nbvscout_explore_bench
  SOURCES simulated_robot.cpp bench_explore.cpp wall_deviation.cpp
  DEPS nbvscout_world nbvscout_explorer nbvscout_app nbvscout_base nbvscout_safety nbvscout_fit nbvscout_cli_commands
       CLI11::CLI11 nlohmann_json::nlohmann_json)
add_executable(nbvscout-bench-explore main.cpp)
nbvscout_defaults(nbvscout-bench-explore)
target_link_libraries(nbvscout-bench-explore PRIVATE nbvscout_explore_bench CLI11::CLI11)
