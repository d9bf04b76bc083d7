# The loop's schedule table, release timing and measurements.
nbvscout_test(runtime_unit_tests SOURCES runtime_test.cpp DEPS nbvscout_runtime LABELS unit onboard)
