# The world simulator: floor plans (ROS map_server, HouseExpo), wall tracing,
# ray casting with the LMS sensor model, disc-robot kinematics with collision
# checks, and the ground-truth reachable free area.
find_package(PNG REQUIRED)
find_library(POLYCLIPPING_LIBRARY polyclipping REQUIRED)
find_library(POTRACE_LIBRARY potrace REQUIRED)
find_path(POTRACE_INCLUDE_DIR potracelib.h REQUIRED)
nbvscout_library(nbvscout_world
  SOURCES map_file.cpp image_file.cpp ros_map.cpp houseexpo_map.cpp wall_tracer.cpp wall_index.cpp floor_plan.cpp
          simulated_laser.cpp diff_drive_robot.cpp reachable_area.cpp world_config.cpp
  DEPS nbvscout_core nbvscout_layout PNG::PNG nbvscout_yaml_config nbvscout::yaml-cpp nlohmann_json::nlohmann_json ${POLYCLIPPING_LIBRARY} ${POTRACE_LIBRARY})
target_include_directories(nbvscout_world SYSTEM PRIVATE ${POTRACE_INCLUDE_DIR})
add_subdirectory(maps)
