# The "radio" of the link and end-to-end tests: a frame-aware TCP forwarder
# that black-holes, resets and tampers.
add_library(nbvscout_test_tcp_proxy STATIC tcp_proxy.cpp)
nbvscout_defaults(nbvscout_test_tcp_proxy)
target_link_libraries(nbvscout_test_tcp_proxy PUBLIC nbvscout_link nbvscout_link_driver GTest::gtest)
# LinkClientDriver and LinkServerDriver over real loopback TCP.
nbvscout_test(link_tcp_tests
  SOURCES link_tcp_test.cpp
  DEPS nbvscout_test_tcp_proxy
  LABELS unit link)
