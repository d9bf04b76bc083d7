# Google Benchmark binaries; each prints its figures.
find_package(benchmark REQUIRED)

add_executable(bench_fit bench_fit.cpp)
nbvscout_defaults(bench_fit)
target_link_libraries(bench_fit PRIVATE nbvscout_fit nbvscout_carmen benchmark::benchmark)
target_compile_definitions(bench_fit PRIVATE NBVSCOUT_DATA_DIR="${NBVSCOUT_DATA_DIR}")

add_executable(bench_world bench_world.cpp)
nbvscout_defaults(bench_world)
target_link_libraries(bench_world PRIVATE nbvscout_world benchmark::benchmark)
target_compile_definitions(bench_world PRIVATE NBVSCOUT_DATA_DIR="${NBVSCOUT_DATA_DIR}"
                                               NBVSCOUT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

add_executable(sick_link_bench sick_link_bench.cpp)
nbvscout_defaults(sick_link_bench)
target_link_libraries(sick_link_bench PRIVATE nbvscout_sick_driver nbvscout_sensor_server nbvscout_carmen
                      nbvscout_lms_emulator_process benchmark::benchmark)
target_compile_definitions(sick_link_bench PRIVATE NBVSCOUT_DATA_DIR="${NBVSCOUT_DATA_DIR}"
                           NBVSCOUT_LMS_EMULATOR="$<TARGET_FILE:nbvscout-lms-emulator>")
add_dependencies(sick_link_bench nbvscout-lms-emulator)

add_executable(nbvscout_bench_base base_loop_bench.cpp)
nbvscout_defaults(nbvscout_bench_base)
target_link_libraries(nbvscout_bench_base PRIVATE nbvscout_base_loop nbvscout_drive_emulator benchmark::benchmark)


# link_bandwidth_bench: bytes per scan on the radio link vs the raw 0xB0
# telegram for every CARMEN log, and encode/verify timings.
add_executable(link_bandwidth_bench link_bandwidth_bench.cpp)
nbvscout_defaults(link_bandwidth_bench)
target_link_libraries(link_bandwidth_bench PRIVATE nbvscout_link nbvscout_fit nbvscout_fit_link nbvscout_carmen nbvscout_sick
                                                   benchmark::benchmark)
target_include_directories(link_bandwidth_bench PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_definitions(link_bandwidth_bench PRIVATE NBVSCOUT_DATA_DIR="${NBVSCOUT_DATA_DIR}")

# Align + merge per step on a building-size layout (intel log, read in place).
add_executable(layout_bench layout_bench.cpp)
nbvscout_defaults(layout_bench)
target_link_libraries(layout_bench PRIVATE nbvscout_layout nbvscout_carmen benchmark::benchmark)
target_compile_definitions(layout_bench PRIVATE NBVSCOUT_DATA_DIR="${NBVSCOUT_DATA_DIR}")

# onboard_bench: nbvscout-onboard against the emulators: resident memory over
# a long run (--rss_seconds, default 600) and the CPU share at 30 scans/s.
add_executable(onboard_bench onboard_bench.cpp)
nbvscout_defaults(onboard_bench)
target_link_libraries(onboard_bench PRIVATE nbvscout_lms_emulator_process nbvscout_drive_emulator nbvscout_base_config
                                            nbvscout_link_driver benchmark::benchmark)
target_compile_definitions(onboard_bench PRIVATE NBVSCOUT_DATA_DIR="${NBVSCOUT_DATA_DIR}"
  NBVSCOUT_SOURCE_DIR="${PROJECT_SOURCE_DIR}" NBVSCOUT_LMS_EMULATOR="$<TARGET_FILE:nbvscout-lms-emulator>"
  NBVSCOUT_DRIVE_EMULATOR="$<TARGET_FILE:nbvscout-drive-emulator>" NBVSCOUT_ONBOARD="$<TARGET_FILE:nbvscout-onboard>")
add_dependencies(onboard_bench nbvscout-lms-emulator nbvscout-drive-emulator nbvscout-onboard)

# journal_bench: append + fdatasync per record and replay of a long journal
# (offboard/journal), on a real disk (--journal_dir, default the current one).
add_executable(journal_bench journal_bench.cpp)
nbvscout_defaults(journal_bench)
target_link_libraries(journal_bench PRIVATE nbvscout_journal nbvscout_link benchmark::benchmark)

# nbv_planner_bench: one NbvPlanner::plan step on a model built by nbvscout-bench-explore
# (office, and hospital_section from NBVSCOUT_DATA_DIR); mean/p95/max in ms.
add_executable(nbv_planner_bench nbv_planner_bench.cpp)
nbvscout_defaults(nbv_planner_bench)
target_link_libraries(nbv_planner_bench PRIVATE nbvscout_explore_bench benchmark::benchmark)
target_compile_definitions(nbv_planner_bench PRIVATE NBVSCOUT_DATA_DIR="${NBVSCOUT_DATA_DIR}"
                                                     NBVSCOUT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# protective_field_bench: the onboard protective stop's check of one scan.
add_executable(protective_field_bench protective_field_bench.cpp)
nbvscout_defaults(protective_field_bench)
target_link_libraries(protective_field_bench PRIVATE nbvscout_safety benchmark::benchmark)
