find_package(ZLIB REQUIRED)
nbvscout_library(nbvscout_carmen SOURCES carmen_log.cpp DEPS nbvscout_core ZLIB::ZLIB)
