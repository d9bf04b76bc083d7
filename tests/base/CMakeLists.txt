# Onboard code alone (also cross-built for the robot PCs).
nbvscout_test(test_base
  SOURCES kinematics_odometry_test.cpp path_follower_test.cpp drive_channel_test.cpp
          base_config_loader_test.cpp
  DEPS nbvscout_base nbvscout_base_config)
if(TARGET nbvscout_drive_emulator)
  nbvscout_test(test_base_with_emulator SOURCES controller_sim_test.cpp emulated_drive_test.cpp
    DEPS nbvscout_base nbvscout_base_config nbvscout_drive_emulator)
endif()
