# timerfd, signalfd, the poll set, the real-time set-up.
nbvscout_test(hal_os_unit_tests SOURCES hal_os_test.cpp DEPS nbvscout_hal_os LABELS unit onboard)
