# The pose graph of a layout's views and its optimisation (Ceres Solver):
# the global consistency the paper's section 6 names as future work.
# Offboard code: it allocates; it touches no file descriptor.
find_package(Eigen3 REQUIRED NO_MODULE)
find_package(Ceres REQUIRED)
nbvscout_library(nbvscout_posegraph
  SOURCES pose_graph.cpp
  DEPS nbvscout_core Eigen3::Eigen Ceres::ceres)
