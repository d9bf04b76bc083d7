# Browser tests: a real headless Chromium (Debian chromium, chromium-driver)
# driven through chromedriver's W3C WebDriver API. The WebDriver client and
# the chromedriver child process are a library for any browser test.
find_package(PkgConfig REQUIRED)
pkg_check_modules(WEBDRIVER_HTTPLIB REQUIRED IMPORTED_TARGET cpp-httplib)
nbvscout_library(nbvscout_webdriver_client
  SOURCES webdriver.cpp chromedriver_process.cpp temp_dir.cpp
  DEPS PkgConfig::WEBDRIVER_HTTPLIB nlohmann_json::nlohmann_json nbvscout::sodium)

nbvscout_test(monitor_browser_tests
  SOURCES monitor_browser_test.cpp
  DEPS nbvscout_monitor nbvscout_webdriver_client
  LABELS browser
  TIMEOUT 120)
target_compile_definitions(monitor_browser_tests PRIVATE NBVSCOUT_BROWSER_OUT_DIR="${CMAKE_CURRENT_BINARY_DIR}")
