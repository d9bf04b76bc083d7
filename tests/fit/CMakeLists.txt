nbvscout_test(fit_unit_test
  SOURCES clusterer_test.cpp uv_split_fitter_test.cpp vertex_refiner_test.cpp scan_fitter_test.cpp
  DEPS nbvscout_fit)

# Tests on real data and of the offline tools need the host-side libraries
# (not built in onboard-only cross builds).
if(TARGET nbvscout_carmen)
  nbvscout_test(fit_alloc_test SOURCES fit_alloc_test.cpp DEPS nbvscout_fit nbvscout_carmen
    nbvscout_test_heap_counter)
  nbvscout_test(fit_carmen_test SOURCES fit_carmen_test.cpp DEPS nbvscout_fit nbvscout_carmen LABELS data
    TIMEOUT 600)
  nbvscout_test(carmen_reader_test SOURCES carmen_reader_test.cpp DEPS nbvscout_carmen)
endif()
if(TARGET nbvscout)
  nbvscout_test(fit_command_test SOURCES fit_command_test.cpp
    DEPS nbvscout_carmen nlohmann_json::nlohmann_json)
  target_compile_definitions(fit_command_test PRIVATE NBVSCOUT_CLI="$<TARGET_FILE:nbvscout>")
  add_dependencies(fit_command_test nbvscout)
endif()
