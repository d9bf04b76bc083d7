nbvscout_library(nbvscout_fit
  SOURCES breakpoint_clusterer.cpp uv_split_fitter.cpp vertex_refiner.cpp
  DEPS nbvscout_core)
