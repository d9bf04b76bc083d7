# Linked into the allocation tests: replaces the global operator new/delete
# with counting ones (an object library, so the replacement always links).
add_library(nbvscout_test_heap_counter OBJECT heap_counter.cpp)
nbvscout_defaults(nbvscout_test_heap_counter)
target_include_directories(nbvscout_test_heap_counter PUBLIC ${PROJECT_SOURCE_DIR})
