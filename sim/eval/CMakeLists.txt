# Evaluation outside production: the ground-truth coverage of a layout the
# NBV process wrote (the library the tests use, nbvscout-eval the demo uses).
find_package(CLI11 REQUIRED)
nbvscout_library(nbvscout_eval
  SOURCES ground_truth_coverage.cpp
  DEPS nbvscout_world nbvscout_layout)
add_executable(nbvscout-eval main.cpp)
nbvscout_defaults(nbvscout-eval)
target_link_libraries(nbvscout-eval PRIVATE nbvscout_eval nbvscout_explore_bench nbvscout_nbv_app CLI11::CLI11)
