nbvscout_test(monitor_unit_tests
  SOURCES hub_test.cpp server_test.cpp server_auth_test.cpp server_load_test.cpp server_tls_test.cpp
  DEPS nbvscout_monitor
  LABELS unit)
