// nbvscout-sick-stream: runs the LMS driver and the Sick sensor server on the
// configured device and prints one JSON line per scan handed out (its
// polylines, and the raw ranges with --raw). Counters go to stderr at exit.
//
//   nbvscout-sick-stream --config config/sick.yaml [--device /tmp/lms0]
//       [--mode continuous|rate:N|batch:N|mean:N] [--count N] [--seconds S]
#include <CLI/CLI.hpp>
#include <csignal>
#include <cmath>
#include <cstring>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>

#include "hal/os/signal_fd.hpp"
#include "hal/serial/serial_port.hpp"
#include "onboard/sensor_server/link_wait.hpp"
#include "onboard/sensor_server/sick_config.hpp"
#include "onboard/sensor_server/sick_sensor_server.hpp"
#include "onboard/sick/lms_driver.hpp"

namespace {

nlohmann::json to_json(const nbvscout::sensor_server::ServedScan& s, bool raw) {
  nlohmann::json polylines = nlohmann::json::array();
  for (const auto& p : s.fit.polylines) {
    nlohmann::json v = nlohmann::json::array();
    for (const auto& q : s.fit.vertices_of(p)) v.push_back({q.x, q.y});
    polylines.push_back(std::move(v));
  }
  nlohmann::json j{{"seq", s.sequence},
                   {"stamp_s", s.raw.scan.stamp_s},
                   {"beams", s.raw.scan.count},
                   {"averaged", s.raw.header.averaged_scans},
                   {"valid", s.fit.valid_beams},
                   {"latency_us", static_cast<double>(s.ready_ns - s.raw.stamp_ns) * 1e-3},
                   {"polylines", std::move(polylines)}};
  if (raw) {
    nlohmann::json r = nlohmann::json::array();
    for (std::size_t i = 0; i < s.raw.scan.count; ++i) {
      const float v = s.raw.scan.range[i];
      if (std::isfinite(v)) {
        r.push_back(v);
      } else {
        r.push_back(nullptr);
      }
    }
    j["ranges_m"] = std::move(r);
  }
  return j;
}

}  // namespace

int main(int argc, char** argv) {
  namespace ss = nbvscout::sensor_server;
  CLI::App app{"Stream an LMS 2xx (or nbvscout-lms-emulator) as polylines, one JSON line per scan"};
  std::string config_path;
  std::string device;
  std::string mode;
  long count = 0;
  double seconds = 0.0;
  bool raw = false;
  app.add_option("--config", config_path, "config/sick.yaml")->required()->check(CLI::ExistingFile);
  app.add_option("--device", device, "serial device, overrides sick.device");
  app.add_option("--mode", mode, "continuous | rate:1|5|30 | batch:N | mean:N (overrides server.mode)");
  app.add_option("--count", count, "stop after this many scans (0: no limit)");
  app.add_option("--seconds", seconds, "stop after this long (0: no limit)");
  app.add_flag("--raw", raw, "also print the ranges (m)");
  CLI11_PARSE(app, argc, argv);

  std::string error;
  auto config = ss::load_sick_config(config_path, error);
  if (!config) {
    std::cerr << "nbvscout-sick-stream: " << error << "\n";
    return 2;
  }
  if (!device.empty()) config->driver.device = device;
  if (!mode.empty()) {
    const auto m = ss::parse_mode(mode);
    if (!m) {
      std::cerr << "nbvscout-sick-stream: bad --mode '" << mode << "'\n";
      return 2;
    }
    config->start = *m;
  }
  auto server = std::make_unique<ss::SickSensorServer>(config->server);
  if (const auto s = ss::apply(config->start, *server); s != ss::ServerStatus::kOk) {
    std::cerr << "nbvscout-sick-stream: " << ss::describe(s) << "\n";
    return 2;
  }
  auto port = std::make_unique<nbvscout::hal::serial::SerialPort>();
  auto driver = std::make_unique<nbvscout::sick::LmsDriver>(*port, config->driver, *server);
  // SIGINT/SIGTERM through a signalfd, read once per pass of the loop.
  nbvscout::hal::os::SignalFd signals;
  if (signals.open({SIGINT, SIGTERM}) != nbvscout::hal::os::SignalFd::Status::kOk) {
    std::cerr << "nbvscout-sick-stream: signalfd: " << std::strerror(signals.last_error()) << "\n";
    return 1;
  }

  const std::int64_t t0 = nbvscout::hal::serial::SerialPort::now_ns();
  driver->start();
  std::uint64_t seen = 0;
  long printed = 0;
  nbvscout::sick::LinkState last_state = driver->session().state();
  bool stop = false;
  while (!stop) {
    int sig = 0;
    if (signals.read(sig) == nbvscout::hal::os::SignalFd::Status::kOk && sig != 0) break;
    ss::wait_for_link(*port, 5);
    (void)driver->update();
    driver->request_output(server->wanted_output());
    if (driver->session().state() != last_state) {
      last_state = driver->session().state();
      std::cerr << "nbvscout-sick-stream: link " << nbvscout::sick::describe(last_state) << " at "
                << driver->session().baud() << " baud\n";
      const auto& session = driver->session();
      if (last_state == nbvscout::sick::LinkState::kFault) {
        std::cerr << "nbvscout-sick-stream: refused: " << nbvscout::sick::describe(session.refusal()) << "\n";
      }
      if (last_state == nbvscout::sick::LinkState::kIdentifying || last_state == nbvscout::sick::LinkState::kFault) {
        std::cerr << "nbvscout-sick-stream: the LMS lists " << session.error_count() << " error(s)";
        for (const auto& e : session.errors()) {
          std::cerr << " (type " << int{e.type} << ", number " << int{e.number} << ")";
        }
        std::cerr << "\n";
      }
    }
    if (const ss::ServedScan* s = server->latest_after(seen)) {
      seen = s->sequence;
      std::cout << to_json(*s, raw).dump() << "\n";
      ++printed;
    }
    if (server->batch_ready()) {
      nlohmann::json batch = nlohmann::json::array();
      for (const auto& s : server->batch()) batch.push_back(to_json(s, raw));
      std::cout << nlohmann::json{{"batch", std::move(batch)}}.dump() << "\n";
      printed += static_cast<long>(server->batch().size());
      stop = true;
    }
    std::cout.flush();
    if (count > 0 && printed >= count) break;
    if (seconds > 0.0 &&
        nbvscout::sick::LmsDriver::seconds(nbvscout::hal::serial::SerialPort::now_ns() - t0) > seconds) {
      break;
    }
  }
  const auto& f = driver->framer_counters();
  const auto& sc = driver->session().counters();
  std::cerr << nlohmann::json{{"telegrams", f.telegrams},   {"bad_crc", f.bad_crc},
                              {"resyncs", f.resyncs},       {"garbage_bytes", f.garbage_bytes},
                              {"scans", sc.scans},          {"naks", sc.naks},
                              {"timeouts", sc.timeouts},    {"restarts", sc.restarts},
                              {"nodata", sc.nodata},        {"reconnects", sc.reconnects},
                              {"served", server->counters().served}}
                   .dump()
            << "\n";
  return 0;
}
