#include "offboard/monitor/monitor_config.hpp"

#include <yaml-cpp/yaml.h>

#include <cmath>

namespace nbvscout::monitor {

namespace {

template <typename T>
bool read_integer(const YAML::Node& v, const std::string& key, T min, T max, T& out, std::string& error) {
  long long x = 0;
  if (!v.IsScalar() || !YAML::convert<long long>::decode(v, x) || x < static_cast<long long>(min) ||
      x > static_cast<long long>(max)) {
    error = "monitor." + key + ": expected an integer in [" + std::to_string(min) + ", " + std::to_string(max) + "]";
    return false;
  }
  out = static_cast<T>(x);
  return true;
}

bool read_seconds(const YAML::Node& v, const std::string& key, double& out, std::string& error) {
  double x = 0.0;
  if (!v.IsScalar() || !YAML::convert<double>::decode(v, x) || !std::isfinite(x) || x <= 0.0 || x > 3600.0) {
    error = "monitor." + key + ": expected seconds in (0, 3600]";
    return false;
  }
  out = x;
  return true;
}

}  // namespace

std::optional<MonitorConfig> monitor_config_from_yaml(const YAML::Node& node, std::string& error) {
  MonitorConfig c;
  if (!node || node.IsNull()) return c;
  if (!node.IsMap()) {
    error = "monitor: expected a mapping";
    return std::nullopt;
  }
  for (const auto& kv : node) {
    const std::string key = kv.first.as<std::string>("");
    const YAML::Node& v = kv.second;
    bool ok = true;
    if (key == "host") {
      ok = v.IsScalar() && !v.Scalar().empty();
      if (ok) c.host = v.Scalar();
      else error = "monitor.host: expected an address";
    } else if (key == "port") {
      ok = read_integer<std::uint16_t>(v, key, 0, 65535, c.port, error);
    } else if (key == "answer_timeout_s") {
      ok = read_seconds(v, key, c.answer_timeout_s, error);
    } else if (key == "keepalive_s") {
      ok = read_seconds(v, key, c.keepalive_s, error);
    } else if (key == "threads") {
      ok = read_integer<std::uint32_t>(v, key, 2, 256, c.threads, error);
    } else if (key == "max_pending_requests") {
      ok = read_integer<std::uint32_t>(v, key, 1, 1024, c.max_pending_requests, error);
    } else {
      error = "monitor." + key + ": unknown key";
      ok = false;
    }
    if (!ok) return std::nullopt;
  }
  return c;
}

std::optional<MonitorConfig> parse_monitor_config(std::string_view yaml, std::string& error) {
  YAML::Node root;
  try {
    root = YAML::Load(std::string(yaml));
  } catch (const YAML::Exception& e) {
    error = std::string("monitor configuration: ") + e.what();
    return std::nullopt;
  }
  return monitor_config_from_yaml(root, error);
}

}  // namespace nbvscout::monitor
