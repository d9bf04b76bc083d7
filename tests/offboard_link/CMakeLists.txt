# The radio link: codecs, authentication, the resend ring, clamping, the
# state machines (and the key file and config/link.yaml beside them); the
# whole link over real loopback TCP is in driver/.
nbvscout_test(link_unit_tests
  SOURCES wire_codec_test.cpp frame_test.cpp resend_ring_test.cpp command_clamp_test.cpp
          link_protocol_test.cpp key_and_config_test.cpp
  DEPS nbvscout_link nbvscout_link_config nbvscout_link_driver
  LABELS unit link)
if(TARGET nbvscout_carmen)  # not in onboard-only (cross) builds
  nbvscout_test(link_data_tests
    SOURCES local_model_data_test.cpp
    DEPS nbvscout_link nbvscout_fit nbvscout_fit_link nbvscout_carmen
    LABELS data link)
endif()
add_subdirectory(driver)
