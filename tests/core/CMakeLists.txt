nbvscout_test(core_unit_tests SOURCES core_test.cpp DEPS nbvscout_core)
