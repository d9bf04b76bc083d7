// nbvscout-link-peer: the base's end of the radio link for running
// nbvscout-onboard without the offboard NBV process: it listens where
// config/link.yaml says (or --port), authenticates the robot with the key
// file, acks everything, prints one JSON line per LocalModel, Status,
// RawScan and command ack on stdout, and sends the commands typed on stdin,
// one per line:
//   stop | path X Y [X Y ...] | rotate ANGLE_RAD [RATE_RAD_S] | view360 [RATE_RAD_S]
//   speed 1|5|30 | batch N | averaging N | continuous on|off | raw | quit
// Offboard tooling: it allocates freely.
#include <poll.h>
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <iostream>
#include <sstream>
#include <string>

#include "hal/net/socket_address.hpp"
#include "offboard_link/driver/key_file.hpp"
#include "offboard_link/driver/link_server_driver.hpp"
#include "offboard_link/link_config.hpp"
#include "offboard_link/link_server.hpp"

namespace {

namespace lk = nbvscout::link;

bool parse_command(const std::string& line, lk::Command& c, bool& quit) {
  std::istringstream in(line);
  std::string verb;
  in >> verb;
  c = lk::Command{};
  if (verb == "quit") {
    quit = true;
    return false;
  }
  if (verb == "stop") {
    c.kind = lk::CommandKind::kStop;
  } else if (verb == "path") {
    c.kind = lk::CommandKind::kWaypointPath;
    double x = 0.0;
    double y = 0.0;
    while (c.waypoint_count < lk::kMaxWaypoints && in >> x >> y) {
      c.waypoints[c.waypoint_count++] = lk::Waypoint{x, y, 0.3};
    }
    if (c.waypoint_count == 0) return false;
  } else if (verb == "rotate") {
    c.kind = lk::CommandKind::kRotate;
    c.rate_rad_s = 0.8;
    if (!(in >> c.angle_rad)) return false;
    in >> c.rate_rad_s;
  } else if (verb == "view360") {
    c.kind = lk::CommandKind::kView360;
    c.rate_rad_s = 0.8;
    in >> c.rate_rad_s;
  } else if (verb == "speed") {
    unsigned n = 0;
    if (!(in >> n)) return false;
    c.kind = lk::CommandKind::kSetSpeedMode;
    c.scans_per_s = static_cast<std::uint8_t>(n);
  } else if (verb == "batch") {
    c.kind = lk::CommandKind::kSetBatch;
    if (!(in >> c.batch)) return false;
  } else if (verb == "averaging") {
    unsigned n = 0;
    if (!(in >> n)) return false;
    c.kind = lk::CommandKind::kSetAveraging;
    c.averaging = static_cast<std::uint8_t>(n);
  } else if (verb == "continuous") {
    std::string on;
    in >> on;
    c.kind = lk::CommandKind::kSetContinuous;
    c.continuous = on != "off";
  } else if (verb == "raw") {
    c.kind = lk::CommandKind::kRequestRawScan;
  } else {
    return false;
  }
  return true;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"The base's end of the radio link, for running nbvscout-onboard without the NBV process"};
  std::string config_path;
  std::string key_path;
  std::string listen_host;
  unsigned port = 0;
  bool quiet_status = false;
  app.add_option("--config", config_path, "config/link.yaml")->required()->check(CLI::ExistingFile);
  app.add_option("--key", key_path, "key file (overrides link.key_file)");
  app.add_option("--listen", listen_host, "address to bind (overrides link.listen_host)");
  app.add_option("--port", port, "TCP port (overrides link.server_port)");
  app.add_flag("--no-status", quiet_status, "do not print Status lines");
  CLI11_PARSE(app, argc, argv);

  std::string error;
  const auto config = lk::load_link_config(config_path, error);
  if (!config) {
    std::fprintf(stderr, "nbvscout-link-peer: %s\n", error.c_str());
    return 2;
  }
  lk::LinkKey key;
  std::string message;
  if (nbvscout::link::load_key_file(key_path.empty() ? config->key_file : std::filesystem::path(key_path), key,
                                   message) != nbvscout::link::KeyFileError::kOk) {
    std::fprintf(stderr, "nbvscout-link-peer: %s\n", message.c_str());
    return 2;
  }
  const auto address = nbvscout::hal::net::SocketAddress::parse(listen_host.empty() ? config->listen_host : listen_host,
                                                           static_cast<std::uint16_t>(port == 0 ? config->server_port : port));
  if (!address) {
    std::fprintf(stderr, "nbvscout-link-peer: not a numeric listen address\n");
    return 2;
  }
  lk::LinkServer server(key, config->server, 0x9EE7);
  nbvscout::link::LinkServerDriver driver(server);
  if (driver.listen(*address) != nbvscout::hal::net::NetStatus::kOk) {
    std::fprintf(stderr, "nbvscout-link-peer: cannot listen: %s\n", std::strerror(driver.last_error()));
    return 1;
  }
  std::fprintf(stderr, "nbvscout-link-peer: listening on port %u\n", driver.port());
  std::string input;
  bool stdin_open = true;
  bool quit = false;
  while (!quit) {
    driver.run_once(std::chrono::milliseconds(10), lk::LinkClock::now());
    while (const auto m = server.pop_model()) {
      std::printf("{\"model\":%u,\"stamp_s\":%.6f,\"pose\":[%.4f,%.4f,%.4f],\"polylines\":%u,\"vertices\":%u}\n",
                  m->model_seq, m->stamp_s, m->odometry.x, m->odometry.y, m->odometry.theta, m->polyline_count,
                  m->vertex_count);
    }
    while (const auto s = server.pop_status()) {
      if (quiet_status) continue;
      std::printf("{\"status\":%.3f,\"state\":%u,\"faults\":%u,\"pose\":[%.4f,%.4f,%.4f],\"counters\":[",
                  s->stamp_s, static_cast<unsigned>(s->state), s->faults, s->odometry.x, s->odometry.y,
                  s->odometry.theta);
      for (std::size_t i = 0; i < s->counter_count; ++i) {
        std::printf("%s%llu", i == 0 ? "" : ",", static_cast<unsigned long long>(s->counters[i]));
      }
      std::printf("]}\n");
    }
    while (const auto r = server.pop_raw_scan()) std::printf("{\"raw_scan\":%.6f,\"beams\":%u}\n", r->stamp_s, r->count);
    while (const auto a = server.pop_command_ack()) {
      std::printf("{\"ack\":%llu,\"result\":%u}\n", static_cast<unsigned long long>(a->id), static_cast<unsigned>(a->result));
    }
    std::fflush(stdout);
    if (!stdin_open) continue;
    pollfd p{STDIN_FILENO, POLLIN, 0};
    if (::poll(&p, 1, 0) <= 0) continue;
    char buffer[512];
    const ssize_t n = ::read(STDIN_FILENO, buffer, sizeof(buffer));
    if (n <= 0) {
      stdin_open = false;
      continue;
    }
    input.append(buffer, static_cast<std::size_t>(n));
    std::size_t eol;
    while ((eol = input.find('\n')) != std::string::npos) {
      const std::string line = input.substr(0, eol);
      input.erase(0, eol + 1);
      lk::Command c;
      if (parse_command(line, c, quit)) {
        if (!server.send_command(c)) std::fprintf(stderr, "nbvscout-link-peer: no robot connected\n");
      } else if (!quit && !line.empty()) {
        std::fprintf(stderr, "nbvscout-link-peer: cannot parse '%s'\n", line.c_str());
      }
    }
  }
  return 0;
}
