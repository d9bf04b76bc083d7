// MonitorConfig: where the navigation monitor listens and how long it waits.
// Read from a YAML mapping (the `monitor:` section of the offboard process's
// configuration, or a file of its own); keys state their units in their
// names (_s seconds). Absent keys keep their defaults; unknown keys and
// values of the wrong type are errors.
//   host: 127.0.0.1          # listen address; loopback unless set otherwise
//   port: 8080               # TCP port; 0 = any free port (MonitorServer::port())
//   answer_timeout_s: 3.0    # how long a POST waits for the session's answer
//   keepalive_s: 15.0        # event-stream comment interval (detects dropped clients)
//   threads: 8               # HTTP worker threads (each event stream holds one)
//   max_pending_requests: 16 # queued requests beyond which a POST gets 503
//
// Memory: the parsed document while loading. Complexity: O(document size).
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

namespace YAML {
class Node;
}

namespace nbvscout::monitor {

struct MonitorConfig {
  std::string host = "127.0.0.1";
  std::uint16_t port = 8080;
  double answer_timeout_s = 3.0;
  double keepalive_s = 15.0;
  std::uint32_t threads = 8;
  std::uint32_t max_pending_requests = 16;
};

[[nodiscard]] std::optional<MonitorConfig> monitor_config_from_yaml(const YAML::Node& node, std::string& error);
[[nodiscard]] std::optional<MonitorConfig> parse_monitor_config(std::string_view yaml, std::string& error);

}  // namespace nbvscout::monitor
