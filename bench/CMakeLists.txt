find_package(benchmark REQUIRED)

# Align + merge per step on a building-size layout (intel log, read in place).
add_executable(layout_bench layout_bench.cpp)
nbvscout_defaults(layout_bench)
target_link_libraries(layout_bench PRIVATE nbvscout_layout nbvscout_carmen benchmark::benchmark)
target_compile_definitions(layout_bench PRIVATE NBVSCOUT_DATA_DIR="${NBVSCOUT_DATA_DIR}")
