# Onboard code alone (also cross-built for the robot PCs).
nbvscout_test(sensor_server_unit_tests
  SOURCES sensor_server_test.cpp sick_config_test.cpp
  DEPS nbvscout_sensor_server nbvscout_sick_config
  LABELS unit)
