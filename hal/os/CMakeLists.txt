# hal/os: the process's own descriptors and settings for the onboard loop:
# the timerfd, the signalfd, the poll set, the real-time set-up and the
# non-blocking log output.
nbvscout_library(nbvscout_hal_os SOURCES timer_fd.cpp signal_fd.cpp poller.cpp realtime_setup.cpp
  nonblocking_output.cpp)
