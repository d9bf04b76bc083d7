# The next-best-view planner (Gonzalez-Banos et al. 1999, section 4) and the
# frontier baselines it is benchmarked against, all on the layout's safe
# region F. Offboard code: it may allocate; it touches no file descriptor
# beyond the config file it is given.
nbvscout_library(nbvscout_nbv
  SOURCES planner_params.cpp planner_config.cpp view_estimator.cpp free_space_graph.cpp region_raster.cpp free_edge_closer.cpp nbv_planner.cpp
          frontier_planner.cpp
  DEPS nbvscout_layout nbvscout_yaml_config nbvscout::yaml-cpp)
