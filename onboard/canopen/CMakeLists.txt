# onboard/canopen: CANopen (CiA 301) and CiA 402 codecs and state machines,
# pure and header-only: bytes in, bytes out, no file descriptor.
add_library(nbvscout_canopen INTERFACE)
target_include_directories(nbvscout_canopen INTERFACE ${PROJECT_SOURCE_DIR})
target_compile_features(nbvscout_canopen INTERFACE cxx_std_20)
target_link_libraries(nbvscout_canopen INTERFACE nbvscout_core)
