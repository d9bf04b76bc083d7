# nbvscout-link-peer: the base's end of the radio link, for running
# nbvscout-onboard against the emulators without the offboard NBV process.
find_package(CLI11 REQUIRED)
add_executable(nbvscout-link-peer main.cpp)
nbvscout_defaults(nbvscout-link-peer)
target_link_libraries(nbvscout-link-peer PRIVATE nbvscout_link_driver nbvscout_link_config CLI11::CLI11)
