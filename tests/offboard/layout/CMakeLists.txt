nbvscout_test(layout_unit_tests
  SOURCES local_model_test.cpp alignment_test.cpp merge_test.cpp io_test.cpp geometry_test.cpp segment_grid_walk_test.cpp
    view_graph_test.cpp pose_fusion_test.cpp
  DEPS nbvscout_layout
  LABELS unit)
nbvscout_test(layout_ground_truth_tests
  SOURCES ground_truth_leak_test.cpp
  DEPS nbvscout_layout nbvscout_world nbvscout_fit
  LABELS unit)
