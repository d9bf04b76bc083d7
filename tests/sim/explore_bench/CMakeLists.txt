# sim/explore_bench: the simulated robot on hand-made rooms, and the
# benchmark's production loop on the shipped office map.
nbvscout_test(explore_bench_tests
  SOURCES simulated_robot_test.cpp bench_explore_test.cpp wall_deviation_test.cpp
  DEPS nbvscout_explore_bench nlohmann_json::nlohmann_json
  LABELS unit
  TIMEOUT 480)  # the office run takes about 160 s under ASan (every scan streamed while driving is aligned)
