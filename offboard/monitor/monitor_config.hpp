// MonitorConfig: where the navigation monitor listens and how long it waits.
// Read from a YAML mapping (the `monitor:` section of the offboard process's
// configuration, or a file of its own); keys state their units in their
// names (_s seconds). Absent keys keep their defaults; unknown keys and
// values of the wrong type are errors. The keys, units, ranges and docs are
// one field table (monitor_config.cpp, yaml_config/field_table.hpp).
//   host: 127.0.0.1          # listen address; loopback unless set otherwise
//   port: 8080               # TCP port; 0 = any free port (MonitorServer::port())
//   answer_timeout_s: 3.0    # how long a POST waits for the session's answer
//   keepalive_s: 15.0        # event-stream comment interval (detects dropped clients)
//   threads: 8               # HTTP workers for the page and the API
//   max_event_streams: 8     # open pages (event streams); each has a worker of its own, a 9th gets 503
//   max_pending_requests: 16 # queued requests beyond which a POST gets 503
//   token_file: PATH         # a fixed access token (32-128 hex digits, mode 600); default: random per run
//   allowed_hosts: [name]    # Host names besides localhost, 127.0.0.1, [::1] and `host` (with the port)
//   tls_cert_file: PATH      # PEM certificate and key: serve HTTPS (both or neither)
//   tls_key_file: PATH
// Relative paths are taken from the working directory. The token file is
// read here, so a missing, malformed or group/other-accessible file is a
// configuration error naming the file.
//
// Memory: the parsed document while loading. Complexity: O(document size).
#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <iosfwd>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "yaml_config/origins.hpp"

namespace YAML {
class Node;
}

namespace nbvscout::monitor {

struct MonitorConfig {
  std::string host = "127.0.0.1";
  std::uint16_t port = 8080;
  double answer_timeout_s = 3.0;
  double keepalive_s = 15.0;
  std::uint32_t threads = 8;  // for everything but event streams
  std::uint32_t max_event_streams = 8;
  std::uint32_t max_pending_requests = 16;
  std::filesystem::path token_file;  // empty: a random token per start
  std::string token;                 // read from token_file
  std::vector<std::string> allowed_hosts;
  std::filesystem::path tls_cert_file;
  std::filesystem::path tls_key_file;
};

// The access token in `path`: 32 to 128 hex digits and optional trailing
// whitespace, in a regular file its owner only may access (as ssh requires
// of private keys). nullopt with the reason, naming the file, otherwise.
[[nodiscard]] std::optional<std::string> read_token_file(const std::filesystem::path& path, std::string& error);

[[nodiscard]] std::optional<MonitorConfig> monitor_config_from_yaml(const YAML::Node& node, std::string& error);
[[nodiscard]] std::optional<MonitorConfig> parse_monitor_config(std::string_view yaml, std::string& error);

// Every field but the token itself, one line each with its unit and the file
// it came from (`origins`, relative to the section), keys prefixed by `prefix`.
void print_monitor_config(std::ostream& out, const MonitorConfig& c, const std::string& prefix,
                          const yaml_config::Origins& origins);

}  // namespace nbvscout::monitor
