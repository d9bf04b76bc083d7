#include "tests/browser/webdriver.hpp"

#include <httplib.h>
#include <sodium.h>

#include <cmath>
#include <fstream>
#include <thread>

namespace nbvscout::browser_test {

namespace {

using nlohmann::json;

constexpr const char* kElementKey = "element-6066-11e4-a52e-4f735466cecf";  // W3C web element identifier

}  // namespace

WebDriver::WebDriver(std::uint16_t driver_port, std::chrono::seconds command_timeout)
    : client_(std::make_unique<httplib::Client>("127.0.0.1", driver_port)) {
  client_->set_connection_timeout(2, 0);
  client_->set_read_timeout(static_cast<time_t>(command_timeout.count()), 0);
  client_->set_write_timeout(static_cast<time_t>(command_timeout.count()), 0);
}

WebDriver::~WebDriver() { delete_session(); }

std::optional<json> WebDriver::command(const char* method, const std::string& path, const json& body,
                                       std::string& error) {
  httplib::Result r{nullptr, httplib::Error::Unknown};
  const std::string m = method;
  if (m == "GET") {
    r = client_->Get(path);
  } else if (m == "DELETE") {
    r = client_->Delete(path);
  } else {
    r = client_->Post(path, body.dump(), "application/json");
  }
  if (!r) {
    error = m + " " + path + ": " + httplib::to_string(r.error());
    return std::nullopt;
  }
  json j = json::parse(r->body, nullptr, false);
  if (j.is_discarded() || !j.is_object() || !j.contains("value")) {
    error = m + " " + path + ": HTTP " + std::to_string(r->status) + ", not a WebDriver answer: " + r->body.substr(0, 200);
    return std::nullopt;
  }
  if (r->status != 200) {
    const json& v = j["value"];
    error = m + " " + path + ": " + (v.is_object() ? v.value("error", "error") + ": " + v.value("message", "") : r->body);
    return std::nullopt;
  }
  return std::move(j["value"]);
}

bool WebDriver::new_session(const ChromiumOptions& options, std::string& error) {
  if (options.user_data_dir.empty()) {
    error = "a fresh user data dir is required";
    return false;
  }
  json args = {"--headless",
               "--no-sandbox",
               "--disable-gpu",
               "--no-first-run",
               "--disable-background-networking",
               "--disable-component-update",
               "--disable-sync",
               "--user-data-dir=" + options.user_data_dir.string(),
               "--window-size=" + std::to_string(options.width) + "," + std::to_string(options.height)};
  for (const std::string& a : options.extra_args) args.push_back(a);
  const json caps = {
      {"capabilities",
       {{"alwaysMatch",
         {{"browserName", "chrome"},
          {"goog:chromeOptions", {{"binary", options.binary.string()}, {"args", std::move(args)}}}}}}}};
  const auto v = command("POST", "/session", caps, error);
  if (!v) return false;
  if (!v->contains("sessionId") || !(*v)["sessionId"].is_string()) {
    error = "new session: no sessionId in " + v->dump();
    return false;
  }
  session_ = (*v)["sessionId"].get<std::string>();
  return true;
}

void WebDriver::delete_session() {
  if (session_.empty()) return;
  std::string ignored;
  (void)command("DELETE", "/session/" + session_, json::object(), ignored);
  session_.clear();
}

bool WebDriver::navigate(const std::string& url, std::string& error) {
  return command("POST", "/session/" + session_ + "/url", {{"url", url}}, error).has_value();
}

std::optional<std::string> WebDriver::find_element(const std::string& css, std::string& error) {
  const auto v = command("POST", "/session/" + session_ + "/element", {{"using", "css selector"}, {"value", css}}, error);
  if (!v || !v->is_object() || !v->contains(kElementKey)) return std::nullopt;
  return (*v)[kElementKey].get<std::string>();
}

std::optional<json> WebDriver::execute(const std::string& script, std::string& error, const json& args) {
  return command("POST", "/session/" + session_ + "/execute/sync", {{"script", script}, {"args", args}}, error);
}

bool WebDriver::click(const std::string& element, std::string& error) {
  return command("POST", "/session/" + session_ + "/element/" + element + "/click", json::object(), error)
      .has_value();
}

bool WebDriver::click_at(double x, double y, std::string& error) {
  const json pointer = {
      {"type", "pointer"},
      {"id", "mouse"},
      {"parameters", {{"pointerType", "mouse"}}},
      {"actions", json::array({{{"type", "pointerMove"}, {"duration", 0}, {"origin", "viewport"},
                                {"x", std::lround(x)}, {"y", std::lround(y)}},
                               {{"type", "pointerDown"}, {"button", 0}},
                               {{"type", "pointerUp"}, {"button", 0}}})}};
  if (!command("POST", "/session/" + session_ + "/actions", {{"actions", json::array({pointer})}}, error)) return false;
  return command("DELETE", "/session/" + session_ + "/actions", json::object(), error).has_value();
}

bool WebDriver::wait_until(const std::string& script, std::chrono::milliseconds timeout, std::string& error) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  json last;
  while (true) {
    const auto v = execute(script, error);
    if (!v) return false;
    if (v->is_boolean() && v->get<bool>()) return true;
    last = *v;
    if (std::chrono::steady_clock::now() > deadline) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  error = "timed out after " + std::to_string(timeout.count()) + " ms waiting for: " + script + " (last " +
          last.dump() + ")";
  return false;
}

bool WebDriver::screenshot(const std::filesystem::path& png, std::string& error) {
  const auto v = command("GET", "/session/" + session_ + "/screenshot", json::object(), error);
  if (!v || !v->is_string()) {
    if (error.empty()) error = "screenshot: expected a base64 string";
    return false;
  }
  const std::string b64 = v->get<std::string>();
  std::string bytes(b64.size(), '\0');
  std::size_t n = 0;
  if (sodium_base642bin(reinterpret_cast<unsigned char*>(bytes.data()), bytes.size(), b64.data(), b64.size(),
                        nullptr, &n, nullptr, sodium_base64_VARIANT_ORIGINAL) != 0) {
    error = "screenshot: bad base64";
    return false;
  }
  bytes.resize(n);
  std::ofstream out(png, std::ios::binary);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  if (!out) {
    error = "cannot write " + png.string();
    return false;
  }
  return true;
}

}  // namespace nbvscout::browser_test
