# The nbvscout-nbv process: its configuration (unit), the real process
# against the real simulator and nbvscout-onboard (e2e), and what it links.
if(TARGET nbvscout_nbv_app)
  nbvscout_test(explorer_config_tests SOURCES offboard_config_test.cpp DEPS nbvscout_nbv_app LABELS unit explorer)
endif()
# nbvscout-nbv --print-config: the real program, nothing opened.
if(TARGET nbvscout-nbv)
  nbvscout_test(nbv_print_config_tests SOURCES nbv_print_config_program_test.cpp LABELS explorer)
  target_compile_definitions(nbv_print_config_tests PRIVATE NBVSCOUT_NBV="$<TARGET_FILE:nbvscout-nbv>")
  add_dependencies(nbv_print_config_tests nbvscout-nbv)
  target_include_directories(nbv_print_config_tests PRIVATE ${PROJECT_SOURCE_DIR})  # tests/support
endif()
# The real nbvscout-nbv against the real simulator and nbvscout-onboard (e2e).
# Coverage from its layouts by sim/eval and nbvscout-eval.
if(TARGET nbvscout-nbv AND TARGET nbvscout-sim AND TARGET nbvscout-onboard)
  nbvscout_test(explorer_process_tests SOURCES nbv_process_test.cpp
    DEPS nbvscout_explorer nbvscout_monitor nbvscout_nbv_app nbvscout_eval nlohmann_json::nlohmann_json
    LABELS e2e explorer TIMEOUT 240)
  target_compile_definitions(explorer_process_tests PRIVATE
    NBVSCOUT_SIM="$<TARGET_FILE:nbvscout-sim>"
    NBVSCOUT_ONBOARD="$<TARGET_FILE:nbvscout-onboard>"
    NBVSCOUT_NBV="$<TARGET_FILE:nbvscout-nbv>"
    NBVSCOUT_EVAL="$<TARGET_FILE:nbvscout-eval>")
  add_dependencies(explorer_process_tests nbvscout-sim nbvscout-onboard nbvscout-nbv nbvscout-eval)
endif()
# The production NBV process links nothing of the simulator (issue 15): no
# potrace (GPL-2+), no libpng.
if(TARGET nbvscout-nbv)
  add_test(NAME NbvProcess.LinksNoSimulatorLibrary
           COMMAND sh -c "if ldd \"$1\" | grep -E 'libpotrace|libpng'; then exit 1; fi" sh $<TARGET_FILE:nbvscout-nbv>)
  set_tests_properties(NbvProcess.LinksNoSimulatorLibrary PROPERTIES LABELS "unit;explorer")
endif()
