#include "offboard/monitor/monitor_config.hpp"

#include <array>
#include <cctype>
#include <fstream>
#include <iterator>

#include "yaml_config/field_table.hpp"

namespace nbvscout::monitor {

namespace {

using yaml_config::field;
using C = MonitorConfig;

constexpr yaml_config::Range kAny{};
constexpr yaml_config::Range kSeconds{0.0, 3600.0, true};

// The monitor: mapping; every key optional (MonitorConfig's initialisers are
// the defaults); allowed_hosts (a list) and the token are code after the read.
constexpr std::array<yaml_config::Field<C>, 10> kFields{
    field<&C::host>("host", "", kAny, "listen address"),
    field<&C::port>("port", "", {0, 65535}, "TCP port; 0: any free port"),
    field<&C::answer_timeout_s>("answer_timeout_s", "s", kSeconds, "how long a POST waits for the session's answer"),
    field<&C::keepalive_s>("keepalive_s", "s", kSeconds, "event-stream comment interval"),
    field<&C::threads>("threads", "", {2, 256}, "HTTP workers for the page and the API"),
    field<&C::max_event_streams>("max_event_streams", "", {1, 256}, "open pages, each with a worker of its own"),
    field<&C::max_pending_requests>("max_pending_requests", "", {1, 1024}, "queued requests beyond which a POST gets 503"),
    field<&C::token_file>("token_file", "", kAny, "a fixed access token (mode 600); none: random per run"),
    field<&C::tls_cert_file>("tls_cert_file", "", kAny, "PEM certificate: serve HTTPS"),
    field<&C::tls_key_file>("tls_key_file", "", kAny, "PEM key"),
};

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
  error = yaml_config::read_table<C>(node, kFields, c, "monitor", yaml_config::Presence::kOptional, {"allowed_hosts"});
  if (error.empty() && c.host.empty()) error = "monitor.host: must be an address, got ''";
  if (error.empty() && !c.token_file.empty()) {
    std::optional<std::string> token = read_token_file(c.token_file, error);
    if (token) c.token = std::move(*token);
    else error = "monitor.token_file: " + error;
  }
  if (const YAML::Node v = node && node.IsMap() ? node["allowed_hosts"] : YAML::Node(YAML::NodeType::Undefined);
      error.empty() && v) {
    bool ok = v.IsSequence();
    for (std::size_t i = 0; ok && i < v.size(); ++i) {
      const std::string name = v[i].IsScalar() ? v[i].Scalar() : std::string();
      const bool bracketed = name.size() > 2 && name.front() == '[' && name.back() == ']';
      ok = !name.empty() && name.find_first_of("/ \t") == std::string::npos &&
           (name.find(':') == std::string::npos || bracketed);
      if (ok) c.allowed_hosts.push_back(name);
    }
    if (!ok) error = "monitor.allowed_hosts: expected a list of host names without a port ([...] for IPv6)";
  }
  if (error.empty() && c.tls_cert_file.empty() != c.tls_key_file.empty()) {
    error = "monitor: tls_cert_file and tls_key_file go together (both or neither)";
  }
  if (!error.empty()) return std::nullopt;
  return c;
}

void print_monitor_config(std::ostream& out, const MonitorConfig& c, const std::string& prefix,
                          const yaml_config::Origins& origins) {
  yaml_config::print_table<C>(out, kFields, c, prefix, origins);
  std::string hosts;
  for (const std::string& h : c.allowed_hosts) hosts += (hosts.empty() ? "" : ", ") + h;
  const auto o = origins.find("allowed_hosts");
  yaml_config::print_line(out, yaml_config::key_path(prefix, "allowed_hosts"), "[" + hosts + "]", "",
                          o == origins.end() ? "default" : o->second, "Host names besides localhost and host");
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
