nbvscout_test(test_base
  SOURCES kinematics_odometry_test.cpp path_follower_test.cpp drive_channel_test.cpp
          base_config_loader_test.cpp controller_sim_test.cpp emulated_drive_test.cpp
  DEPS nbvscout_base nbvscout_base_config nbvscout_drive_emulator)
