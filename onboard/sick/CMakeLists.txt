nbvscout_library(nbvscout_sick SOURCES telegram.cpp measured_values.cpp)
