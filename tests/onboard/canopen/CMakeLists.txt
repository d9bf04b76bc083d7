nbvscout_test(test_canopen SOURCES canopen_codec_test.cpp cia402_test.cpp sdo_client_heartbeat_test.cpp
  DEPS nbvscout_canopen)
