nbvscout_test(world_unit_test
  SOURCES raycast_test.cpp robot_test.cpp area_test.cpp maps_test.cpp config_test.cpp
  DEPS nbvscout_world)
target_compile_definitions(world_unit_test PRIVATE NBVSCOUT_MAKE_OFFICE_MAP="$<TARGET_FILE:make_office_map>")
add_dependencies(world_unit_test make_office_map)
nbvscout_test(world_alloc_test SOURCES world_alloc_test.cpp DEPS nbvscout_world nbvscout_test_heap_counter)
nbvscout_test(world_shared_maps_test SOURCES shared_maps_test.cpp DEPS nbvscout_world LABELS data)
