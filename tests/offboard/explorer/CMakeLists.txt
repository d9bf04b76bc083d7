# The offboard NBV process: ExplorationSession on hand-made events (unit).
nbvscout_test(explorer_unit_tests
  SOURCES exploration_session_test.cpp link_model_adapter_test.cpp relocalisation_test.cpp
  DEPS nbvscout_explorer nbvscout_fit
  LABELS unit explorer)
