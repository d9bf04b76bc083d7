find_package(CLI11 REQUIRED)
find_package(nlohmann_json REQUIRED)
nbvscout_library(nbvscout_lms_emulator
  SOURCES lms_device.cpp lms_emulator.cpp carmen_scan_source.cpp
  DEPS nbvscout_sick nbvscout_carmen nbvscout_hal_serial)
add_executable(nbvscout-lms-emulator main.cpp)
nbvscout_defaults(nbvscout-lms-emulator)
target_link_libraries(nbvscout-lms-emulator PRIVATE nbvscout_lms_emulator nbvscout_hal_os CLI11::CLI11
                      nlohmann_json::nlohmann_json)
# Runs the program as a child process (HIL tests, benchmarks).
nbvscout_library(nbvscout_lms_emulator_process SOURCES emulator_process.cpp)
