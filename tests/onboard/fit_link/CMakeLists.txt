nbvscout_test(fit_link_tests SOURCES fit_to_link_test.cpp DEPS nbvscout_fit_link LABELS unit)
