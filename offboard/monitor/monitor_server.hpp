// MonitorServer: the navigation monitor's web server (cpp-httplib). It
// serves the page (web/, embedded in the binary at build time), the state as
// server-sent events and as JSON, and turns the page's buttons and map
// clicks into requests for the session through MonitorHub:
//   GET  /?token=T        exchanges the run's token for the session cookie,
//                         redirects to /
//   GET  /, /monitor.js, /monitor.css   the page (/ needs the session)
//   GET  /events          text/event-stream, "event: state" with the state
//                         document on connect and after every publish
//                         (coalesced), a comment every keepalive_s
//   GET  /api/state       the latest state document
//   POST /api/next        ask the planner for the next position
//   POST /api/goal        {"x": m, "y": m} world frame: go there
//   POST /api/pause, /api/resume
//   POST /api/continuous  {"on": true|false}: laser continuous mode
// A POST answers {"accepted": b, "message": "..."}: 200 accepted, 409
// refused by the session, 503 no answer within its deadline (or the queue
// is full), 400 malformed body (with the reason in "message").
// Who may ask is AccessPolicy's decision (token, cookie, Host, Origin,
// Content-Type: 401, 403, 415 before any handler runs).
// Capacity: each event stream holds a worker while it is open, so the pool
// has config.threads workers plus one per allowed stream
// (max_event_streams); a stream beyond that gets 503, and the page and the
// API always find a worker. One request per connection (no keep-alive), so
// an idle browser connection holds no worker.
// Deadlines: a POST's deadline is answer_timeout_s after its connection
// arrived, or sooner if the client says so (`Prefer: wait=N`, RFC 7240).
// A request that waited for a worker past its deadline is answered 503 and
// never reaches the session; otherwise it waits for the session's answer
// only until its deadline (QueueWaitPool measures the wait).
// TLS when tls_cert_file and tls_key_file are set (cpp-httplib's
// SSLServer, OpenSSL). Listening beyond loopback without TLS is allowed
// with a warning (warnings()).
// start() binds before returning (so port() is known and a busy port is an
// error there) and runs the server on its own thread; stop() ends every
// event stream and joins it. The hub must outlive the server.
//
// Memory: cpp-httplib's worker threads (threads + max_event_streams) and
// per-connection buffers; one state document copy per event stream.
// Complexity: each request O(size of the state document) at most.
#pragma once

#include <atomic>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "offboard/monitor/access_policy.hpp"
#include "offboard/monitor/monitor_config.hpp"
#include "offboard/monitor/monitor_hub.hpp"

namespace httplib {
class Server;
}

namespace nbvscout::monitor {

class QueueWaitPool;

class MonitorServer {
 public:
  MonitorServer(MonitorHub& hub, const MonitorConfig& config);
  ~MonitorServer();
  MonitorServer(const MonitorServer&) = delete;
  MonitorServer& operator=(const MonitorServer&) = delete;

  [[nodiscard]] bool start(std::string& error);
  void stop();
  [[nodiscard]] std::uint16_t port() const noexcept { return port_; }
  // http(s)://host:port/?token=T: the URL to open (and to print).
  [[nodiscard]] std::string url() const;
  // The run's access token (after start()).
  [[nodiscard]] std::string token() const;
  // Things the operator should know (after start()): listening beyond
  // loopback without TLS.
  [[nodiscard]] const std::vector<std::string>& warnings() const noexcept { return warnings_; }

 private:
  void install_routes();
  void install_access_checks();

  MonitorHub& hub_;
  MonitorConfig config_;
  std::unique_ptr<httplib::Server> server_;
  std::thread thread_;
  std::uint16_t port_ = 0;
  bool tls_ = false;
  std::optional<AccessPolicy> policy_;       // made once the port is known, before the first request
  std::atomic<QueueWaitPool*> pool_{nullptr};  // owned by server_ while it listens
  std::atomic<std::uint32_t> streams_{0};
  std::vector<std::string> warnings_;
  std::atomic<bool> stopping_{false};  // ends the event streams (wait_for_state)
};

}  // namespace nbvscout::monitor
