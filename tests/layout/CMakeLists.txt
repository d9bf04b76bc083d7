nbvscout_test(layout_unit_tests
  SOURCES local_model_test.cpp alignment_test.cpp merge_test.cpp io_test.cpp
  DEPS nbvscout_layout
  LABELS unit)
