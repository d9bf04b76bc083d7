# The navigation monitor (issue 9): a web page served by the offboard NBV
# process with cpp-httplib (Debian's libcpp-httplib-dev ships it as a shared
# library with a pkg-config file). The page's files (web/) are embedded in
# the library at build time by embed_web.cmake.
find_package(PkgConfig REQUIRED)
pkg_check_modules(HTTPLIB REQUIRED IMPORTED_TARGET cpp-httplib)
find_package(nlohmann_json REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(Threads REQUIRED)

set(web_files
  ${CMAKE_CURRENT_SOURCE_DIR}/web/index.html
  ${CMAKE_CURRENT_SOURCE_DIR}/web/monitor.js
  ${CMAKE_CURRENT_SOURCE_DIR}/web/monitor.css)
set(web_cpp ${CMAKE_CURRENT_BINARY_DIR}/web_assets.cpp)
add_custom_command(
  OUTPUT ${web_cpp}
  COMMAND ${CMAKE_COMMAND} -DOUT=${web_cpp} "-DFILES=${web_files}" -P ${CMAKE_CURRENT_SOURCE_DIR}/embed_web.cmake
  DEPENDS ${web_files} ${CMAKE_CURRENT_SOURCE_DIR}/embed_web.cmake
  COMMENT "Embedding the monitor page"
  VERBATIM)

nbvscout_library(nbvscout_monitor
  SOURCES
    user_request.cpp
    state_json.cpp
    monitor_hub.cpp
    monitor_config.cpp
    access_policy.cpp
    queue_wait_pool.cpp
    monitor_server.cpp
    ${web_cpp}
  DEPS nbvscout_layout nbvscout_yaml_config PkgConfig::HTTPLIB nlohmann_json::nlohmann_json yaml-cpp nbvscout::sodium
       Threads::Threads)
