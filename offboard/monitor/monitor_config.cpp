#include "offboard/monitor/monitor_config.hpp"

#include <yaml-cpp/yaml.h>

#include <cctype>
#include <cmath>
#include <fstream>
#include <iterator>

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

bool read_path(const YAML::Node& v, const std::string& key, std::filesystem::path& out, std::string& error) {
  if (!v.IsScalar() || v.Scalar().empty()) {
    error = "monitor." + key + ": expected a file path";
    return false;
  }
  out = v.Scalar();
  return true;
}

}  // namespace

std::optional<std::string> read_token_file(const std::filesystem::path& path, std::string& error) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::file_status st = fs::status(path, ec);
  if (ec || !fs::is_regular_file(st)) {
    error = "monitor token file " + path.string() + ": " + (ec ? ec.message() : std::string("not a regular file"));
    return std::nullopt;
  }
  const fs::perms others = fs::perms::group_all | fs::perms::others_all;
  if ((st.permissions() & others) != fs::perms::none) {
    error = "monitor token file " + path.string() +
            " must not be accessible by group or others (chmod 600 " + path.string() + ")";
    return std::nullopt;
  }
  std::ifstream in(path, std::ios::binary);
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (!in.good() && !in.eof()) {
    error = "monitor token file " + path.string() + ": cannot be read";
    return std::nullopt;
  }
  while (!text.empty() && std::isspace(static_cast<unsigned char>(text.back())) != 0) text.pop_back();
  const bool hex = !text.empty() && text.find_first_not_of("0123456789abcdefABCDEF") == std::string::npos;
  if (!hex || text.size() < 32 || text.size() > 128) {
    error = "monitor token file " + path.string() + " must hold 32 to 128 hex digits";
    return std::nullopt;
  }
  return text;
}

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
    } else if (key == "max_event_streams") {
      ok = read_integer<std::uint32_t>(v, key, 1, 256, c.max_event_streams, error);
    } else if (key == "max_pending_requests") {
      ok = read_integer<std::uint32_t>(v, key, 1, 1024, c.max_pending_requests, error);
    } else if (key == "token_file") {
      std::filesystem::path file;
      ok = read_path(v, key, file, error);
      if (ok) {
        std::optional<std::string> token = read_token_file(file, error);
        ok = token.has_value();
        if (ok) c.token = std::move(*token);
        else error = "monitor.token_file: " + error;
      }
    } else if (key == "allowed_hosts") {
      ok = v.IsSequence();
      for (std::size_t i = 0; ok && i < v.size(); ++i) {
        const std::string name = v[i].IsScalar() ? v[i].Scalar() : std::string();
        const bool bracketed = name.size() > 2 && name.front() == '[' && name.back() == ']';
        ok = !name.empty() && name.find_first_of("/ \t") == std::string::npos &&
             (name.find(':') == std::string::npos || bracketed);
        if (ok) c.allowed_hosts.push_back(name);
      }
      if (!ok) error = "monitor.allowed_hosts: expected a list of host names without a port ([...] for IPv6)";
    } else if (key == "tls_cert_file") {
      ok = read_path(v, key, c.tls_cert_file, error);
    } else if (key == "tls_key_file") {
      ok = read_path(v, key, c.tls_key_file, error);
    } else {
      error = "monitor." + key + ": unknown key";
      ok = false;
    }
    if (!ok) return std::nullopt;
  }
  if (c.tls_cert_file.empty() != c.tls_key_file.empty()) {
    error = "monitor: tls_cert_file and tls_key_file go together (both or neither)";
    return std::nullopt;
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
