// MonitorServer: the navigation monitor's web server (cpp-httplib). It
// serves the page (web/, embedded in the binary at build time), the state as
// server-sent events and as JSON, and turns the page's buttons and map
// clicks into requests for the session through MonitorHub:
//   GET  /, /monitor.js, /monitor.css   the page
//   GET  /events          text/event-stream, "event: state" with the state
//                         document on connect and after every publish
//                         (coalesced), a comment every keepalive_s
//   GET  /api/state       the latest state document
//   POST /api/next        ask the planner for the next position
//   POST /api/goal        {"x": m, "y": m} world frame: go there
//   POST /api/pause, /api/resume
//   POST /api/continuous  {"on": true|false}: laser continuous mode
// A POST answers {"accepted": b, "message": "..."}: 200 accepted, 409
// refused by the session, 503 no answer within answer_timeout_s (or the
// queue is full), 400 malformed body (with the reason in "message").
// start() binds before returning (so port() is known and a busy port is an
// error there) and runs the server on its own thread; stop() ends every
// event stream and joins it. The hub must outlive the server.
//
// Memory: cpp-httplib's worker threads (config.threads) and per-connection
// buffers; one state document copy per event stream. Complexity: each
// request O(size of the state document) at most.
#pragma once

#include <atomic>
#include <cstdint>
#include <memory>
#include <string>
#include <thread>

#include "offboard/monitor/monitor_config.hpp"
#include "offboard/monitor/monitor_hub.hpp"

namespace httplib {
class Server;
}

namespace nbvscout::monitor {

class MonitorServer {
 public:
  MonitorServer(MonitorHub& hub, const MonitorConfig& config);
  ~MonitorServer();
  MonitorServer(const MonitorServer&) = delete;
  MonitorServer& operator=(const MonitorServer&) = delete;

  [[nodiscard]] bool start(std::string& error);
  void stop();
  [[nodiscard]] std::uint16_t port() const noexcept { return port_; }
  // http://host:port/
  [[nodiscard]] std::string url() const;

 private:
  void install_routes();

  MonitorHub& hub_;
  MonitorConfig config_;
  std::unique_ptr<httplib::Server> server_;
  std::thread thread_;
  std::uint16_t port_ = 0;
  std::atomic<bool> stopping_{false};  // ends the event streams (wait_for_state)
};

}  // namespace nbvscout::monitor
