// nbvscout-onboard: the robot PC's program, one real-time loop over the
// LMS serial link, the base's CAN bus and the radio link (OnboardLoop).
//
//   nbvscout-onboard --config config/robot.yaml [--duration S] [--print-config]
//
// --print-config loads and validates the configuration as a run would,
// prints every effective value (key = value unit   (file)   # doc) and exits
// 0 without opening any device, socket or file but the configs.
// A configuration error is one line on stderr naming the key, and exit
// status 2, before any device is opened; so is a device whose lock another
// process holds (another nbvscout-onboard on the same robot), naming its
// PID. Refused real-time requests are warnings. SIGINT/SIGTERM (or --duration) stop the motors first, then the
// program exits 0, printing its counters and each task's timing as one JSON
// line on stdout (exit 1 if the base did not stand still in time).
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <iostream>
#include <memory>
#include <string>

#include "hal/os/monotonic_clock.hpp"
#include "onboard/app/onboard_loop.hpp"
#include "onboard/app/robot_config.hpp"

namespace {

void usage(std::FILE* to) {
  std::fprintf(to,
               "usage: nbvscout-onboard --config FILE [--duration S] [--print-config]\n"
               "  --config FILE   config/robot.yaml (sick, base, link, sensing, runtime)\n"
               "  --duration S    stop as on SIGTERM after S seconds (default: run until a signal)\n"
               "  --print-config  print every effective value with its unit and file, then exit\n");
}

void warn(const char* what, nbvscout::hal::os::RealtimeResult r, int err) {
  if (r == nbvscout::hal::os::RealtimeResult::kRefused) {
    std::fprintf(stderr, "nbvscout-onboard: warning: %s refused (%s); carrying on without it\n", what,
                 std::strerror(err));
  }
}

void print_report(const nbvscout::app::OnboardLoop& loop) {
  namespace rt = nbvscout::runtime;
  const auto& c = loop.counters();
  const auto& b = loop.base().status();
  const auto& l = loop.link_client().counters();
  const auto& sess = loop.sick_driver().session().counters();
  std::printf("{\"stopped_cleanly\":%s,\"wakeups\":%llu,\"timer_ticks\":%llu,\"missed_ticks\":%llu,",
              loop.stopped_cleanly() ? "true" : "false", static_cast<unsigned long long>(c.wakeups),
              static_cast<unsigned long long>(c.timer_ticks), static_cast<unsigned long long>(c.missed_ticks));
  std::printf("\"scans\":%llu,\"scans_dropped\":%llu,\"served\":%llu,\"models_submitted\":%llu,"
              "\"models_acked\":%llu,\"models_dropped\":%llu,\"commands\":%llu,\"commands_refused\":%llu,",
              static_cast<unsigned long long>(sess.scans), static_cast<unsigned long long>(loop.scans_dropped()),
              static_cast<unsigned long long>(loop.sensor_server().counters().served),
              static_cast<unsigned long long>(c.models_submitted), static_cast<unsigned long long>(l.models_acked),
              static_cast<unsigned long long>(c.models_dropped), static_cast<unsigned long long>(c.commands),
              static_cast<unsigned long long>(c.commands_refused));
  std::printf("\"field_checks\":%llu,\"field_blocked_scans\":%llu,\"protective_stops\":%llu,"
              "\"protective_refusals\":%llu,",
              static_cast<unsigned long long>(c.field_checks), static_cast<unsigned long long>(c.field_blocked_scans),
              static_cast<unsigned long long>(c.protective_stops),
              static_cast<unsigned long long>(c.protective_refusals));
  std::printf("\"can_rx\":%llu,\"can_tx\":%llu,\"base_ticks\":%llu,\"pose\":[%.4f,%.4f,%.4f],\"tasks\":{",
              static_cast<unsigned long long>(c.can_rx_frames), static_cast<unsigned long long>(c.can_tx_frames),
              static_cast<unsigned long long>(b.ticks), b.pose.x, b.pose.y, b.pose.theta);
  for (std::size_t i = 0; i < rt::kSchedule.size(); ++i) {
    const rt::TaskSpec& s = rt::kSchedule[i];
    const rt::TaskStats& t = loop.stats(s.task);
    std::printf("%s\"%.*s\":{\"runs\":%llu,\"overruns\":%llu,\"skipped\":%llu,\"latency_p999_us\":%.1f,"
                "\"latency_max_us\":%.1f,\"run_p999_us\":%.1f,\"run_max_us\":%.1f}",
                i == 0 ? "" : ",", static_cast<int>(s.name.size()), s.name.data(),
                static_cast<unsigned long long>(t.runs), static_cast<unsigned long long>(t.overruns),
                static_cast<unsigned long long>(t.skipped_releases),
                static_cast<double>(t.latency.quantile_ns(0.999)) * 1e-3,
                static_cast<double>(t.worst_latency_ns) * 1e-3,
                static_cast<double>(t.run_time.quantile_ns(0.999)) * 1e-3, static_cast<double>(t.worst_run_ns) * 1e-3);
  }
  std::printf("}}\n");
  std::fflush(stdout);
}

}  // namespace

int main(int argc, char** argv) {
  std::string config_path;
  double duration_s = 0.0;
  bool print_config = false;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--help" || a == "-h") {
      usage(stdout);
      return 0;
    }
    if (a == "--print-config") {
      print_config = true;
      continue;
    }
    if ((a == "--config" || a == "--duration") && i + 1 < argc) {
      const std::string v = argv[++i];
      if (a == "--config") {
        config_path = v;
      } else {
        char* end = nullptr;
        errno = 0;
        duration_s = std::strtod(v.c_str(), &end);
        if (errno != 0 || end == v.c_str() || *end != '\0' || !(duration_s >= 0.0)) {
          std::fprintf(stderr, "nbvscout-onboard: --duration: expected seconds >= 0, got '%s'\n", v.c_str());
          return 2;
        }
      }
      continue;
    }
    std::fprintf(stderr, "nbvscout-onboard: unknown argument '%s'\n", a.c_str());
    usage(stderr);
    return 2;
  }
  if (config_path.empty()) {
    usage(stderr);
    return 2;
  }

  std::string error;
  const auto config = nbvscout::app::load_robot_config(config_path, error);
  if (!config) {
    std::fprintf(stderr, "nbvscout-onboard: %s\n", error.c_str());
    return 2;
  }
  if (print_config) {
    nbvscout::app::print_robot_config(std::cout, *config);
    return std::cout.flush() ? 0 : 1;
  }
  auto loop = std::make_unique<nbvscout::app::OnboardLoop>(*config);
  if (!loop->configure(error)) {
    std::fprintf(stderr, "nbvscout-onboard: %s\n", error.c_str());
    return 2;
  }
  nbvscout::hal::os::RealtimeOutcome rt;
  if (!loop->activate({}, rt, error)) {
    std::fprintf(stderr, "nbvscout-onboard: %s\n", error.c_str());
    return loop->device_locked() ? 2 : 1;
  }
  warn("CPU affinity (runtime.cpu)", rt.affinity, rt.affinity_errno);
  warn("mlockall (runtime.mlockall)", rt.lock_memory, rt.lock_errno);
  warn("SCHED_FIFO (runtime.sched_fifo)", rt.sched_fifo, rt.sched_errno);
  std::fprintf(stderr, "nbvscout-onboard: running (%s); SIGINT or SIGTERM stops the motors, then exits\n",
               config_path.c_str());

  const std::int64_t deadline =
      duration_s > 0.0 ? nbvscout::hal::os::now_ns() + static_cast<std::int64_t>(duration_s * 1e9) : 0;
  while (!loop->finished()) {
    loop->read();
    loop->update();
    loop->write();
    if (deadline != 0 && loop->phase() == nbvscout::app::OnboardLoop::Phase::kActive &&
        nbvscout::hal::os::now_ns() >= deadline) {
      loop->request_stop();
    }
  }
  // The log lines the loop had no chance to write (the loop is over: waiting is fine now).
  for (nbvscout::app::EventLog& log = loop->log(); !log.empty();) {
    const auto line = log.front();
    std::fwrite(line.data(), 1, line.size(), stderr);
    log.consume(line.size());
  }
  print_report(*loop);
  std::fprintf(stderr, "nbvscout-onboard: %s\n",
               loop->stopped_cleanly() ? "base at rest, exiting" : "base not confirmed at rest, exiting");
  return loop->stopped_cleanly() ? 0 : 1;
}
