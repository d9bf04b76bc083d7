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
