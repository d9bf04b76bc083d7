nbvscout_test(monitor_unit_tests
  SOURCES hub_test.cpp server_test.cpp
  DEPS nbvscout_monitor
  LABELS unit)
