# core/: the vocabulary every other folder shares (plane geometry, angles, the
# CAN frame, the laser scan). Header-only value types; depends on nothing.
add_library(nbvscout_core INTERFACE)
target_compile_features(nbvscout_core INTERFACE cxx_std_20)
target_include_directories(nbvscout_core INTERFACE ${PROJECT_SOURCE_DIR})
