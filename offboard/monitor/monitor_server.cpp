#include "offboard/monitor/monitor_server.hpp"

#include <httplib.h>
#include <sys/socket.h>

#include <chrono>
#include <cmath>
#include <nlohmann/json.hpp>

#include "offboard/monitor/web_assets.hpp"

namespace nbvscout::monitor {

namespace {

using nlohmann::json;

void reply(httplib::Response& res, int status, bool accepted, const std::string& message) {
  res.status = status;
  res.set_header("Cache-Control", "no-store");
  res.set_content(json{{"accepted", accepted}, {"message", message}}.dump(-1, ' ', false, json::error_handler_t::replace),
                  "application/json");
}

// The body as a JSON object, or an error message for a 400.
bool parse_object(const std::string& body, json& out, std::string& error) {
  out = json::parse(body, nullptr, false);
  if (out.is_discarded()) {
    error = "body is not valid JSON";
    return false;
  }
  if (!out.is_object()) {
    error = "body must be a JSON object";
    return false;
  }
  return true;
}

bool finite_number(const json& j, const char* key, double& out, std::string& error) {
  const auto it = j.find(key);
  if (it == j.end() || !it->is_number() || !std::isfinite(it->get<double>())) {
    error = std::string("\"") + key + "\" must be a finite number (metres, world frame)";
    return false;
  }
  out = it->get<double>();
  return true;
}

}  // namespace

MonitorServer::MonitorServer(MonitorHub& hub, const MonitorConfig& config)
    : hub_(hub), config_(config), server_(std::make_unique<httplib::Server>()) {}

MonitorServer::~MonitorServer() { stop(); }

std::string MonitorServer::url() const { return "http://" + config_.host + ":" + std::to_string(port_) + "/"; }

bool MonitorServer::start(std::string& error) {
  if (thread_.joinable()) {
    error = "the monitor is already running";
    return false;
  }
  stopping_ = false;
  server_ = std::make_unique<httplib::Server>();
  const std::size_t threads = config_.threads;
  server_->new_task_queue = [threads] { return new httplib::ThreadPool(threads); };
  server_->set_payload_max_length(64 * 1024);
  // cpp-httplib's default sets SO_REUSEPORT, with which a second monitor on
  // the same port would share it silently; SO_REUSEADDR alone still allows a
  // restart while old connections linger in TIME_WAIT.
  server_->set_socket_options([](socket_t sock) {
    int yes = 1;
    (void)::setsockopt(sock, SOL_SOCKET, SO_REUSEADDR, &yes, sizeof(yes));
  });
  install_routes();
  if (config_.port == 0) {
    const int p = server_->bind_to_any_port(config_.host);
    if (p <= 0) {
      error = "cannot listen on " + config_.host + " (any port)";
      return false;
    }
    port_ = static_cast<std::uint16_t>(p);
  } else {
    if (!server_->bind_to_port(config_.host, config_.port)) {
      error = "cannot listen on " + config_.host + ":" + std::to_string(config_.port) + " (in use, or no such address)";
      return false;
    }
    port_ = config_.port;
  }
  thread_ = std::thread([this] { server_->listen_after_bind(); });
  // stop() only ends a server that is running: wait until it is (bounded).
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(5);
  while (!server_->is_running()) {
    if (std::chrono::steady_clock::now() > deadline) {
      error = "the monitor's server thread did not start";
      stop();
      return false;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  return true;
}

void MonitorServer::stop() {
  if (!thread_.joinable()) return;
  stopping_ = true;
  hub_.wake_streams();
  server_->stop();
  thread_.join();
}

void MonitorServer::install_routes() {
  for (const WebAsset& asset : web_assets()) {
    // cpp-httplib's patterns are regular expressions: the dots are literal.
    std::string pattern;
    for (const char ch : asset.path) {
      if (ch == '.') pattern += '\\';
      pattern += ch;
    }
    server_->Get(pattern, [asset](const httplib::Request&, httplib::Response& res) {
      res.set_header("Cache-Control", "no-cache");
      res.set_content(asset.body.data(), asset.body.size(), std::string(asset.content_type).c_str());
    });
  }

  server_->Get("/api/state", [this](const httplib::Request&, httplib::Response& res) {
    res.set_header("Cache-Control", "no-store");
    res.set_content(hub_.state(), "application/json");
  });

  server_->Get("/events", [this](const httplib::Request&, httplib::Response& res) {
    res.set_header("Cache-Control", "no-store");
    res.set_header("X-Accel-Buffering", "no");
    hub_.stream_opened();
    const auto keepalive = std::chrono::milliseconds(static_cast<long long>(config_.keepalive_s * 1000.0));
    // Per stream: the sequence number last sent; the first call sends the current state.
    auto sent = std::make_shared<std::optional<std::uint64_t>>();
    res.set_chunked_content_provider(
        "text/event-stream",
        [this, sent, keepalive](std::size_t, httplib::DataSink& sink) {
          std::string state;
          std::uint64_t seq = 0;
          std::string chunk;
          if (!sent->has_value()) {
            state = hub_.state(&seq);
            chunk = "retry: 1000\n";
          } else if (!hub_.wait_for_state(**sent, keepalive, stopping_, state, seq)) {
            if (stopping_) return false;
            const std::string comment = ": keepalive\n\n";
            return sink.write(comment.data(), comment.size());
          }
          chunk += "event: state\ndata: " + state + "\n\n";
          if (!sink.write(chunk.data(), chunk.size())) return false;
          *sent = seq;
          hub_.event_sent();
          return true;
        },
        [this](bool) { hub_.stream_closed(); });
  });

  const auto request = [this](RequestKind kind) {
    return [this, kind](const httplib::Request& req, httplib::Response& res) {
      UserRequest r;
      r.kind = kind;
      std::string error;
      json body;
      if (kind == RequestKind::kGoTo || kind == RequestKind::kContinuous) {
        bool ok = parse_object(req.body, body, error);
        if (ok && kind == RequestKind::kGoTo) {
          ok = finite_number(body, "x", r.goal.x, error) && finite_number(body, "y", r.goal.y, error);
        } else if (ok) {
          const auto on = body.find("on");
          ok = on != body.end() && on->is_boolean();
          if (ok) r.on = on->get<bool>();
          else error = "\"on\" must be true or false";
        }
        if (!ok) {
          hub_.bad_request();
          reply(res, 400, false, error);
          return;
        }
      }
      const auto timeout = std::chrono::milliseconds(static_cast<long long>(config_.answer_timeout_s * 1000.0));
      const std::optional<RequestAnswer> answer = hub_.submit(r, timeout);
      if (!answer) {
        reply(res, 503, false, std::string("no answer from the NBV session to ") + to_string(kind));
      } else {
        reply(res, answer->accepted ? 200 : 409, answer->accepted, answer->message);
      }
    };
  };
  server_->Post("/api/next", request(RequestKind::kPlanNext));
  server_->Post("/api/goal", request(RequestKind::kGoTo));
  server_->Post("/api/pause", request(RequestKind::kPause));
  server_->Post("/api/resume", request(RequestKind::kResume));
  server_->Post("/api/continuous", request(RequestKind::kContinuous));
}

}  // namespace nbvscout::monitor
