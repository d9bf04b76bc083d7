nbvscout_test(fit_unit_test
  SOURCES clusterer_test.cpp uv_split_fitter_test.cpp vertex_refiner_test.cpp scan_fitter_test.cpp
  DEPS nbvscout_fit)

# Tests on real data need the host-side CARMEN reader (not built in
# onboard-only cross builds).
if(TARGET nbvscout_carmen)
  nbvscout_test(fit_alloc_test SOURCES fit_alloc_test.cpp DEPS nbvscout_fit nbvscout_carmen
    nbvscout_test_heap_counter)
  nbvscout_test(fit_carmen_test SOURCES fit_carmen_test.cpp DEPS nbvscout_fit nbvscout_carmen LABELS data
    TIMEOUT 600)
endif()
