# The offline nbvscout command: layout (unit, and on the real logs: data)
# and the fit command run as a process.
nbvscout_test(layout_cli_tests
  SOURCES cli_test.cpp
  DEPS nbvscout_cli_commands
  LABELS unit)
nbvscout_test(layout_data_tests
  SOURCES layout_data_test.cpp
  DEPS nbvscout_cli_commands
  LABELS data)
nbvscout_test(fit_command_test SOURCES fit_command_test.cpp
  DEPS nbvscout_carmen nlohmann_json::nlohmann_json)
target_compile_definitions(fit_command_test PRIVATE NBVSCOUT_CLI="$<TARGET_FILE:nbvscout>")
add_dependencies(fit_command_test nbvscout)
