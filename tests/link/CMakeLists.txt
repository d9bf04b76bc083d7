# The radio link: codecs, authentication, the resend ring, clamping, the
# state machines, and the whole link over real loopback TCP.
nbvscout_test(link_unit_tests
  SOURCES wire_codec_test.cpp frame_test.cpp resend_ring_test.cpp command_clamp_test.cpp
          link_protocol_test.cpp key_and_config_test.cpp
  DEPS nbvscout_link nbvscout_link_config nbvscout_link_driver
  LABELS unit link)
# The "radio" of the link and end-to-end tests: a frame-aware TCP forwarder
# that black-holes, resets and tampers.
add_library(nbvscout_test_tcp_proxy STATIC tcp_proxy.cpp)
nbvscout_defaults(nbvscout_test_tcp_proxy)
target_link_libraries(nbvscout_test_tcp_proxy PUBLIC nbvscout_link nbvscout_link_driver GTest::gtest)
nbvscout_test(link_tcp_tests
  SOURCES link_tcp_test.cpp
  DEPS nbvscout_test_tcp_proxy
  LABELS unit link)
if(TARGET nbvscout_carmen)  # not in onboard-only (cross) builds
  nbvscout_test(link_data_tests
    SOURCES local_model_data_test.cpp
    DEPS nbvscout_link nbvscout_fit nbvscout_carmen
    LABELS data link)
endif()
