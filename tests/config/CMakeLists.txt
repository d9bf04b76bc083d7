# config/: the shipped files, across every program that reads them.
nbvscout_test(config_files_tests SOURCES sensing_once_test.cpp
  DEPS nbvscout_app nbvscout_nbv_app nbvscout_hil_sim nbvscout_world nbvscout::yaml-cpp LABELS unit)
