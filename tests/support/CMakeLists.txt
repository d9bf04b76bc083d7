# Fixtures that more than one folder's suite includes (header-only besides
# this library): child_process.hpp, scene.hpp, sim_harness.hpp, temp_dir.hpp,
# worlds.hpp.

# Linked into the allocation tests: replaces the global operator new/delete
# with counting ones (an object library, so the replacement always links).
add_library(nbvscout_test_heap_counter OBJECT heap_counter.cpp)
nbvscout_defaults(nbvscout_test_heap_counter)
target_include_directories(nbvscout_test_heap_counter PUBLIC ${PROJECT_SOURCE_DIR})
