# Google Benchmark binaries; each prints its figures.
find_package(benchmark REQUIRED)

# link_bandwidth_bench: bytes per scan on the radio link vs the raw 0xB0
# telegram for every CARMEN log, and encode/verify timings.
add_executable(link_bandwidth_bench link_bandwidth_bench.cpp)
nbvscout_defaults(link_bandwidth_bench)
target_link_libraries(link_bandwidth_bench PRIVATE nbvscout_link nbvscout_fit nbvscout_carmen nbvscout_sick
                                                   benchmark::benchmark)
target_include_directories(link_bandwidth_bench PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_definitions(link_bandwidth_bench PRIVATE NBVSCOUT_DATA_DIR="${NBVSCOUT_DATA_DIR}")
