// ChromeDriverProcess: chromedriver (Debian's chromium-driver) run as a
// child process on a free loopback port, in a process group of its own so
// that stop() ends it and every Chromium it started, by that group's id.
// start() waits (bounded) until its W3C WebDriver endpoint answers
// GET /status with ready. Test tooling for the browser tests; the driver
// itself is spoken to by WebDriver (webdriver.hpp).
//
// Memory: the paths. Complexity: start polls /status every 50 ms up to the
// timeout; stop waits up to 5 s for the group to exit, then kills it.
#pragma once

#include <sys/types.h>

#include <chrono>
#include <cstdint>
#include <filesystem>
#include <string>

namespace nbvscout::browser_test {

class ChromeDriverProcess {
 public:
  explicit ChromeDriverProcess(std::filesystem::path binary = "/usr/bin/chromedriver") : binary_(std::move(binary)) {}
  ~ChromeDriverProcess() { stop(); }
  ChromeDriverProcess(const ChromeDriverProcess&) = delete;
  ChromeDriverProcess& operator=(const ChromeDriverProcess&) = delete;

  // Its output goes to `log` (appended).
  [[nodiscard]] bool start(const std::filesystem::path& log, std::chrono::milliseconds timeout, std::string& error);
  void stop();
  [[nodiscard]] std::uint16_t port() const noexcept { return port_; }

 private:
  std::filesystem::path binary_;
  pid_t pid_ = -1;
  std::uint16_t port_ = 0;
};

}  // namespace nbvscout::browser_test
