# The emulated LMS 2xx (its telegram replies) and its scan sources (the
# CARMEN logs: data).
nbvscout_test(lms_emulator_unit_tests
  SOURCES lms_device_test.cpp
  DEPS nbvscout_sick nbvscout_lms_emulator
  LABELS unit)
nbvscout_test(sick_link_data_tests
  SOURCES scan_source_test.cpp
  DEPS nbvscout_lms_emulator
  LABELS data)
