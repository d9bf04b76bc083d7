// WebDriver: a small client of the W3C WebDriver HTTP protocol
// (https://www.w3.org/TR/webdriver2/), enough to drive a headless Chromium
// through chromedriver from a C++ test: new session with
// goog:chromeOptions, navigate, find an element by CSS selector, execute a
// script, click an element or a viewport point (Actions API), poll a
// script until it holds, and save a screenshot. Requests go over
// cpp-httplib, bodies are nlohmann::json; every call is bounded by the
// command timeout and reports the driver's error message on failure.
// Reusable by any browser test (the monitor's, the full system's).
//
// Memory: one HTTP client and the session id; a screenshot's bytes while
// saving. Complexity: one HTTP round trip per call (wait_until: one per
// poll, every 50 ms).
#pragma once

#include <chrono>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

namespace httplib {
class Client;
}

namespace nbvscout::browser_test {

struct ChromiumOptions {
  std::filesystem::path binary = "/usr/bin/chromium";
  std::filesystem::path user_data_dir;  // required: a fresh directory per session
  int width = 1000;                     // window, CSS pixels
  int height = 800;
  std::vector<std::string> extra_args;
};

class WebDriver {
 public:
  explicit WebDriver(std::uint16_t driver_port, std::chrono::seconds command_timeout = std::chrono::seconds(30));
  ~WebDriver();
  WebDriver(const WebDriver&) = delete;
  WebDriver& operator=(const WebDriver&) = delete;

  // Headless Chromium with the flags this machine needs (--headless
  // --no-sandbox --disable-gpu --no-first-run --disable-background-networking
  // --disable-component-update --disable-sync) and the given user data dir.
  [[nodiscard]] bool new_session(const ChromiumOptions& options, std::string& error);
  void delete_session();
  [[nodiscard]] bool navigate(const std::string& url, std::string& error);
  // The element's WebDriver reference, nullopt when none matches.
  [[nodiscard]] std::optional<std::string> find_element(const std::string& css, std::string& error);
  // Runs `script` as a function body with `args` (arguments[0], ...); its
  // return value.
  [[nodiscard]] std::optional<nlohmann::json> execute(const std::string& script, std::string& error,
                                                      const nlohmann::json& args = nlohmann::json::array());
  [[nodiscard]] bool click(const std::string& element, std::string& error);
  // A left click at viewport point (x, y), CSS pixels (rounded).
  [[nodiscard]] bool click_at(double x, double y, std::string& error);
  // Polls `script` until it returns true or `timeout` passes.
  [[nodiscard]] bool wait_until(const std::string& script, std::chrono::milliseconds timeout, std::string& error);
  [[nodiscard]] bool screenshot(const std::filesystem::path& png, std::string& error);

  [[nodiscard]] const std::string& session_id() const noexcept { return session_; }

 private:
  [[nodiscard]] std::optional<nlohmann::json> command(const char* method, const std::string& path,
                                                      const nlohmann::json& body, std::string& error);

  std::unique_ptr<httplib::Client> client_;
  std::string session_;
};

}  // namespace nbvscout::browser_test
