# onboard/fit_link: a fitted scan as the radio link carries it (link::LocalModel),
# built the one way the robot sends it and the offline tools replay it.
nbvscout_library(nbvscout_fit_link SOURCES fit_to_link.cpp DEPS nbvscout_fit nbvscout_link)
