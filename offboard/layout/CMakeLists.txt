# The layout model (Gonzalez-Banos et al. 1999, section 3): local models,
# alignment, merging with Clipper in integer millimetres, small and transient
# objects, model I/O. Offboard code: it may allocate; it never touches a file
# descriptor except through the std::ostream / path it is given.
find_package(Eigen3 REQUIRED NO_MODULE)
find_package(PkgConfig REQUIRED)
pkg_check_modules(POLYCLIPPING REQUIRED IMPORTED_TARGET polyclipping)
find_package(nlohmann_json REQUIRED)
find_package(yaml-cpp REQUIRED)
nbvscout_library(nbvscout_layout
  SOURCES
    layout_params.cpp
    local_model_builder.cpp
    safe_region.cpp
    edge_fuser.cpp
    segment_grid.cpp
    region_merger.cpp
    world_ring.cpp
    small_object_map.cpp
    transient_detector.cpp
    line_pose_solver.cpp
    model_aligner.cpp
    view_graph.cpp
    layout_builder.cpp
    relative_pose_error.cpp
    model_svg.cpp
    model_json.cpp
    layout_config.cpp
  DEPS nbvscout_core nbvscout_fit nbvscout_posegraph Eigen3::Eigen PkgConfig::POLYCLIPPING nlohmann_json::nlohmann_json nbvscout_yaml_config yaml-cpp)
