# onboard/runtime: the loop's schedule table and its measurements, and the
# fixed-size structures between its tasks (header-only, no descriptor).
add_library(nbvscout_runtime INTERFACE)
target_include_directories(nbvscout_runtime INTERFACE ${PROJECT_SOURCE_DIR})
target_compile_features(nbvscout_runtime INTERFACE cxx_std_20)
