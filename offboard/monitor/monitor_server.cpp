#include "offboard/monitor/monitor_server.hpp"

#include <httplib.h>
#include <sys/socket.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <nlohmann/json.hpp>

#include "offboard/monitor/queue_wait_pool.hpp"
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

bool is_loopback(const std::string& host) {
  return host == "localhost" || host == "::1" || host == "[::1]" || host.rfind("127.", 0) == 0;
}

// `Prefer: wait=N` (RFC 7240): the client waits N seconds at most.
std::optional<double> preferred_wait_s(const httplib::Request& req) {
  const std::string prefer = req.get_header_value("Prefer");
  const std::size_t at = prefer.find("wait=");
  if (at == std::string::npos) return std::nullopt;
  char* end = nullptr;
  const double s = std::strtod(prefer.c_str() + at + 5, &end);
  if (end == prefer.c_str() + at + 5 || !std::isfinite(s) || s < 0.0) return std::nullopt;
  return s;
}

AccessRequest access_of(const httplib::Request& req, std::string& host, std::string& origin, std::string& auth,
                        std::string& cookie, std::string& type) {
  host = req.get_header_value("Host");
  origin = req.get_header_value("Origin");
  auth = req.get_header_value("Authorization");
  cookie = req.get_header_value("Cookie");
  type = req.get_header_value("Content-Type");
  AccessRequest a;
  a.method = req.method;
  a.host = host;
  a.origin = origin;
  a.authorization = auth;
  a.cookie = cookie;
  a.content_type = type;
  a.has_origin = req.has_header("Origin");
  return a;
}

void refuse_page(httplib::Response& res, int status, const std::string& message) {
  res.status = status;
  res.set_header("Cache-Control", "no-store");
  std::string escaped;
  for (const char ch : message) {
    if (ch == '<') escaped += "&lt;";
    else if (ch == '>') escaped += "&gt;";
    else if (ch == '&') escaped += "&amp;";
    else escaped += ch;
  }
  res.set_content("<!DOCTYPE html><html><head><meta charset=\"utf-8\"><title>nbvscout monitor</title></head><body><p>" +
                      escaped + "</p></body></html>\n",
                  "text/html; charset=utf-8");
}

// Not to be framed by another page (clickjacking), no token in a Referer.
void page_headers(httplib::Response& res) {
  res.set_header("X-Frame-Options", "DENY");
  res.set_header("Content-Security-Policy", "frame-ancestors 'none'");
  res.set_header("Referrer-Policy", "no-referrer");
}

}  // namespace

MonitorServer::MonitorServer(MonitorHub& hub, const MonitorConfig& config)
    : hub_(hub), config_(config), server_(std::make_unique<httplib::Server>()) {}

MonitorServer::~MonitorServer() { stop(); }

std::string MonitorServer::url() const {
  const bool v6 = config_.host.find(':') != std::string::npos && config_.host.front() != '[';
  const std::string host = v6 ? "[" + config_.host + "]" : config_.host;
  return std::string(tls_ ? "https://" : "http://") + host + ":" + std::to_string(port_) + "/?token=" + token();
}

std::string MonitorServer::token() const { return policy_ ? policy_->token() : std::string(); }

bool MonitorServer::start(std::string& error) {
  if (thread_.joinable()) {
    error = "the monitor is already running";
    return false;
  }
  stopping_ = false;
  warnings_.clear();
  tls_ = !config_.tls_cert_file.empty();
  if (tls_) {
    auto ssl = std::make_unique<httplib::SSLServer>(config_.tls_cert_file.c_str(), config_.tls_key_file.c_str());
    if (!ssl->is_valid()) {
      error = "cannot load the TLS certificate " + config_.tls_cert_file.string() + " and key " +
              config_.tls_key_file.string() + " (PEM files, the key matching the certificate)";
      return false;
    }
    server_ = std::move(ssl);
  } else {
    server_ = std::make_unique<httplib::Server>();
  }
  // One worker per allowed event stream on top of `threads` for the rest.
  const std::size_t threads = std::size_t{config_.threads} + config_.max_event_streams;
  server_->new_task_queue = [this, threads] {
    auto* pool = new QueueWaitPool(threads);
    pool_ = pool;
    return pool;
  };
  // One request per connection: an idle kept-alive connection would hold a
  // worker, and a connection's queue wait is then its request's.
  server_->set_keep_alive_max_count(1);
  server_->set_payload_max_length(64 * 1024);
  // cpp-httplib's default sets SO_REUSEPORT, with which a second monitor on
  // the same port would share it silently; SO_REUSEADDR alone still allows a
  // restart while old connections linger in TIME_WAIT.
  server_->set_socket_options([](socket_t sock) {
    int yes = 1;
    (void)::setsockopt(sock, SOL_SOCKET, SO_REUSEADDR, &yes, sizeof(yes));
  });
  install_access_checks();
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
  std::vector<std::string> names = config_.allowed_hosts;
  names.push_back(config_.host);
  // A restart of this server keeps its token, so its open pages stay signed in.
  std::string token = config_.token.empty() && policy_ ? policy_->token() : config_.token;
  policy_.emplace(std::move(token), port_, tls_, names);
  if (!is_loopback(config_.host) && !tls_) {
    warnings_.push_back("the monitor listens on " + config_.host + ":" + std::to_string(port_) +
                        ", beyond loopback, without TLS: its token and session cookie cross the network in clear "
                        "text (set monitor.tls_cert_file and monitor.tls_key_file)");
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
  pool_ = nullptr;
}

void MonitorServer::install_access_checks() {
  server_->set_pre_routing_handler([this](const httplib::Request& req, httplib::Response& res) {
    using Handled = httplib::Server::HandlerResponse;
    std::string host, origin, auth, cookie, type;
    const AccessRequest a = access_of(req, host, origin, auth, cookie, type);
    const bool api = req.path.rfind("/api/", 0) == 0 || req.path == "/events";
    if (api) {
      const AccessDecision d = policy_->check_api(a);
      if (d.status == 0) return Handled::Unhandled;
      hub_.forbidden_request();
      reply(res, d.status, false, d.message);
      return Handled::Handled;
    }
    if (!policy_->host_allowed(host)) {
      hub_.forbidden_request();
      refuse_page(res, 403, "Host '" + host + "' is not this monitor.");
      return Handled::Handled;
    }
    if (req.path != "/" && req.path != "/index.html") return Handled::Unhandled;  // the page's assets, or 404
    page_headers(res);
    if (req.has_param("token")) {
      if (!policy_->token_matches(req.get_param_value("token"))) {
        hub_.forbidden_request();
        refuse_page(res, 403, "Wrong token: open the URL nbvscout-nbv printed for this run.");
        return Handled::Handled;
      }
      res.set_header("Set-Cookie", policy_->set_cookie());
      res.set_header("Cache-Control", "no-store");
      res.set_redirect("/", 302);
      return Handled::Handled;
    }
    if (!policy_->has_session(a)) {
      hub_.forbidden_request();
      refuse_page(res, 401, "Not signed in: open the monitor URL with ?token=... that nbvscout-nbv printed.");
      return Handled::Handled;
    }
    return Handled::Unhandled;
  });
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
      page_headers(res);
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
    if (streams_.fetch_add(1) >= config_.max_event_streams) {
      --streams_;
      res.set_header("Retry-After", "2");
      reply(res, 503, false,
            "too many monitor pages open (max_event_streams " + std::to_string(config_.max_event_streams) + ")");
      return;
    }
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
        [this](bool) {
          hub_.stream_closed();
          --streams_;
        });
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
      // The deadline: answer_timeout_s (or the client's own wait, if shorter)
      // after the connection arrived; the time it queued for a worker is spent.
      double budget_s = config_.answer_timeout_s;
      if (const std::optional<double> wait = preferred_wait_s(req)) {
        budget_s = std::min(budget_s, *wait);
        res.set_header("Preference-Applied", "wait=" + std::to_string(*wait));
      }
      const QueueWaitPool* pool = pool_.load();
      const double queued_s =
          pool != nullptr ? std::chrono::duration<double>(pool->current_queue_wait()).count() : 0.0;
      const auto timeout = std::chrono::milliseconds(static_cast<long long>((budget_s - queued_s) * 1000.0));
      if (timeout.count() <= 0) {
        hub_.expired_request();
        reply(res, 503, false,
              std::string(to_string(kind)) + " waited " + std::to_string(queued_s) +
                  " s for the server, past its deadline: dropped, not carried out");
        return;
      }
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
