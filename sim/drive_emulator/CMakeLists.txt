# sim/drive_emulator: two CiA 402 wheel drives with ground truth, as a
# library (tests run it in-process) and as nbvscout-drive-emulator.
nbvscout_library(nbvscout_drive_emulator SOURCES emulated_drive.cpp drive_emulator.cpp
  DEPS nbvscout_base nbvscout_hal_can)
find_package(CLI11 REQUIRED)
add_executable(nbvscout-drive-emulator main.cpp)
nbvscout_defaults(nbvscout-drive-emulator)
target_link_libraries(nbvscout-drive-emulator PRIVATE nbvscout_drive_emulator nbvscout_base_config CLI11::CLI11)
