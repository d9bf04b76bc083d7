nbvscout_test(posegraph_unit_tests
  SOURCES pose_graph_test.cpp
  DEPS nbvscout_posegraph
  LABELS unit)
