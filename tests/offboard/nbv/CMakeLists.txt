nbvscout_test(nbv_unit_tests
  SOURCES planner_test.cpp planner_config_test.cpp free_edge_closer_test.cpp
  DEPS nbvscout_nbv
  LABELS unit)
