nbvscout_test(sick_protocol_test SOURCES crc_telegram_test.cpp framer_test.cpp measured_values_test.cpp lms_layouts_test.cpp
  DEPS nbvscout_sick)
if(TARGET nbvscout_carmen)
  nbvscout_test(sick_recorded_stream_test SOURCES recorded_stream_test.cpp
    DEPS nbvscout_sick nbvscout_carmen LABELS data)
endif()
