nbvscout_test(sick_link_unit_tests
  SOURCES lms_session_test.cpp lms_device_test.cpp sensor_server_test.cpp sick_config_test.cpp
          serial_port_test.cpp
  DEPS nbvscout_sick nbvscout_sensor_server nbvscout_sick_config nbvscout_lms_emulator nbvscout_hal_serial
  LABELS unit)
nbvscout_test(sick_link_data_tests
  SOURCES scan_source_test.cpp
  DEPS nbvscout_lms_emulator
  LABELS data)
