# The offboard NBV process: ExplorationSession on hand-made events (unit).
nbvscout_test(explorer_unit_tests
  SOURCES exploration_session_test.cpp link_model_adapter_test.cpp relocalisation_test.cpp
  DEPS nbvscout_explorer nbvscout_fit
  LABELS unit explorer)
if(TARGET nbvscout_nbv_app)
  nbvscout_test(explorer_config_tests SOURCES offboard_config_test.cpp DEPS nbvscout_nbv_app LABELS unit explorer)
endif()
# The real nbvscout-nbv against the real simulator and nbvscout-onboard (e2e).
if(TARGET nbvscout-nbv AND TARGET nbvscout-sim AND TARGET nbvscout-onboard)
  nbvscout_test(explorer_process_tests SOURCES nbv_process_test.cpp
    DEPS nbvscout_explorer nbvscout_monitor nlohmann_json::nlohmann_json
    LABELS e2e explorer TIMEOUT 240)
  target_compile_definitions(explorer_process_tests PRIVATE
    NBVSCOUT_SIM="$<TARGET_FILE:nbvscout-sim>"
    NBVSCOUT_ONBOARD="$<TARGET_FILE:nbvscout-onboard>"
    NBVSCOUT_NBV="$<TARGET_FILE:nbvscout-nbv>")
  add_dependencies(explorer_process_tests nbvscout-sim nbvscout-onboard nbvscout-nbv)
endif()
