nbvscout_library(nbvscout_sick SOURCES telegram.cpp measured_values.cpp lms_commands.cpp lms_status.cpp lms_session.cpp DEPS nbvscout_core)
nbvscout_library(nbvscout_sick_driver SOURCES lms_driver.cpp DEPS nbvscout_sick nbvscout_hal_serial)
