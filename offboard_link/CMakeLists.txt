# offboard_link/ is the only code the onboard and offboard programs share:
# the radio link's wire format and transport.
#   nbvscout_link         wire format, payload codecs, authentication, the
#                         client and server state machines (pure, no fd)
#   nbvscout_link_config  config/link.yaml (start-up only; yaml-cpp)
#   nbvscout_link_driver  driver/: the state machines on hal/net sockets, the key file
# libsodium and yaml-cpp as cmake/NbvscoutDeps.cmake provides them (the
# host's packages, or the target's in cross builds).
nbvscout_library(nbvscout_link
  SOURCES ack.cpp command.cpp command_clamp.cpp frame_codec.cpp hello.cpp link_client.cpp
          link_key.cpp link_server.cpp local_model.cpp raw_scan.cpp resend_ring.cpp status.cpp
  DEPS nbvscout_core nbvscout::sodium)
if(NOT NBVSCOUT_FUZZ)
  nbvscout_library(nbvscout_link_config SOURCES link_config.cpp DEPS nbvscout_link nbvscout_yaml_config nbvscout::yaml-cpp)
endif()
if(NOT NBVSCOUT_FUZZ)
  add_subdirectory(driver)
endif()
