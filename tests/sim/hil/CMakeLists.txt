# nbvscout-sim (sim/hil): its parts in-process (unit), and the program as a
# separate process against the real onboard LMS driver and base controller (hil).
nbvscout_test(sim_unit_tests
  SOURCES world_laser_source_test.cpp robot_body_test.cpp drive_coupling_test.cpp sim_config_test.cpp
          sim_command_test.cpp
  DEPS nbvscout_hil_sim nbvscout_base nbvscout_base_config
  LABELS unit)
nbvscout_test(sim_hil_tests
  SOURCES sim_hil_test.cpp
  DEPS nbvscout_hil_sim nbvscout_sim_process nbvscout_sick_driver nbvscout_base_loop nbvscout_base_config
  LABELS hil TIMEOUT 120)
target_compile_definitions(sim_hil_tests PRIVATE NBVSCOUT_SIM="$<TARGET_FILE:nbvscout-sim>")
add_dependencies(sim_hil_tests nbvscout-sim)
# nbvscout-sim --print-config: the real program, nothing opened.
nbvscout_test(sim_print_config_tests SOURCES sim_print_config_program_test.cpp LABELS sim)
target_compile_definitions(sim_print_config_tests PRIVATE NBVSCOUT_SIM="$<TARGET_FILE:nbvscout-sim>")
add_dependencies(sim_print_config_tests nbvscout-sim)
target_include_directories(sim_print_config_tests PRIVATE ${PROJECT_SOURCE_DIR})  # tests/support
# The programs fed hostile inputs (floor plans, --link paths), as processes.
if(TARGET nbvscout-bench-explore AND TARGET nbvscout-lms-emulator)
  nbvscout_test(sim_program_inputs_tests SOURCES program_inputs_test.cpp LABELS unit TIMEOUT 120)
  target_compile_definitions(sim_program_inputs_tests PRIVATE
    NBVSCOUT_SIM="$<TARGET_FILE:nbvscout-sim>"
    NBVSCOUT_BENCH_EXPLORE="$<TARGET_FILE:nbvscout-bench-explore>"
    NBVSCOUT_LMS_EMULATOR="$<TARGET_FILE:nbvscout-lms-emulator>")
  target_include_directories(sim_program_inputs_tests PRIVATE ${PROJECT_SOURCE_DIR})
  add_dependencies(sim_program_inputs_tests nbvscout-sim nbvscout-bench-explore nbvscout-lms-emulator)
endif()
