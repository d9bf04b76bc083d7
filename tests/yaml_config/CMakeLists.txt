nbvscout_test(yaml_config_tests SOURCES compose_test.cpp field_table_test.cpp DEPS nbvscout_yaml_config LABELS unit)
