nbvscout_test(test_virtual_can_bus SOURCES virtual_can_bus_test.cpp DEPS nbvscout_hal_can)
# Runs for real inside the canvm VM (tests/onboard/base); on a kernel without
# CAN its contract tests skip with the reason and only the configuration
# checks run.
nbvscout_test(test_socket_can_bus SOURCES socket_can_bus_test.cpp DEPS nbvscout_hal_can)
