// nbvscout-sim: the emulated robot of a hardware-in-the-loop run (see
// hil_simulator.hpp): the world, an LMS 200 on a pty and the two wheel
// drives on CAN, in one process, in real time.
//
//   nbvscout-sim --map sim/world/maps/office.yaml --start 10,7,0 [--config config/sim.yaml]
//                [--speed-up K] [--link PATH] [--backend socketcan|virtual|auto] [--interface NAME]
//                [--devices-out FILE] [--duration S] [LMS wire faults as nbvscout-lms-emulator]
//   nbvscout-sim [--config config/sim.yaml] --print-config
//
// --print-config loads and validates the configuration, prints every
// effective value (key = value unit   (file)   # doc) and exits 0 without
// opening a pty, the bus or the map (--map and --start are then not needed).
//
// The pty link and the bus default to where the onboard program's config
// files (config/sim.yaml: onboard.*) say its devices are. stdout carries one
// JSON object per line: "started" (devices, map, start), "state" every
// periods.report_s and on the stdin command "state" (true pose, speed,
// collisions, LMS and drive states), "collision" when a wall stops the robot,
// and "stopped" with the counters at exit. stdin takes the commands of
// sim_command.hpp. SIGINT, SIGTERM (and "quit") stop it cleanly, SIGUSR1
// unplugs the LMS; signals arrive through a signalfd. Exit status: 0, 3 if
// the robot collided, 2 for bad options or configuration (a --link path that
// is not an earlier run's pty link, a floor plan that cannot be used), 1 if
// a device cannot be opened, the robot does not fit at the start, or an
// unexpected error.
#include <poll.h>
#include <signal.h>
#include <sys/signalfd.h>
#include <time.h>
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <cmath>
#include <cstdio>
#include <exception>
#include <iostream>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <new>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "hal/serial/pty_device.hpp"
#include "onboard/base/base_config_loader.hpp"
#include "onboard/sensor_server/sick_config.hpp"
#include "sim/hil/hil_simulator.hpp"
#include "sim/hil/sim_command.hpp"
#include "sim/hil/sim_config.hpp"

namespace {

namespace hil = nbvscout::hil;
using json = nlohmann::ordered_json;

std::int64_t monotonic_ns() {
  timespec ts{};
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return static_cast<std::int64_t>(ts.tv_sec) * 1'000'000'000 + ts.tv_nsec;
}

bool parse_pose(const std::string& text, nbvscout::core::Pose2& pose) {
  std::vector<double> v;
  std::stringstream in(text);
  std::string item;
  while (std::getline(in, item, ',')) {
    try {
      std::size_t used = 0;
      v.push_back(std::stod(item, &used));
      if (used != item.size()) return false;
    } catch (const std::logic_error&) {
      return false;
    }
  }
  if (v.size() != 3 || !std::isfinite(v[0]) || !std::isfinite(v[1]) || !std::isfinite(v[2])) return false;
  pose = {v[0], v[1], v[2]};
  return true;
}

void emit(const json& j) {
  std::fputs((j.dump() + "\n").c_str(), stdout);
  std::fflush(stdout);
}

json pose_json(const nbvscout::core::Pose2& p) { return {{"x", p.x}, {"y", p.y}, {"yaw", p.theta}}; }

// How late the loop ran: the longest time between two passes, and the
// passes that came more than kLateNs after the one before.
struct LoopStats {
  static constexpr std::int64_t kLateNs = 10'000'000;
  std::int64_t last_ns = 0;
  std::int64_t max_gap_ns = 0;
  std::uint64_t late = 0;
  void pass(std::int64_t now) {
    if (last_ns != 0) {
      max_gap_ns = std::max(max_gap_ns, now - last_ns);
      if (now - last_ns > kLateNs) ++late;
    }
    last_ns = now;
  }
  [[nodiscard]] json to_json() const {
    return {{"max_gap_ms", static_cast<double>(max_gap_ns) * 1e-6}, {"late_passes", late}};
  }
};

json state_json(const hil::HilState& s, std::uint64_t bad_commands, const LoopStats& loop) {
  namespace cia402 = nbvscout::canopen::cia402;
  return {{"type", "state"},
          {"t", s.t_s},
          {"x", s.pose.x},
          {"y", s.pose.y},
          {"yaw", s.pose.theta},
          {"v", s.v_mps},
          {"omega", s.omega_radps},
          {"odometer_m", s.odometer_m},
          {"collisions", s.collisions},
          {"in_contact", s.in_contact},
          {"sensor", pose_json(s.sensor_pose)},
          {"lms",
           {{"plugged", s.lms_plugged},
            {"streaming", s.lms_streaming},
            {"baud", s.lms_baud},
            {"scans", s.scans_cast},
            {"telegrams", s.scan_telegrams_sent}}},
          {"drives",
           {{"left", {{"state", std::string(cia402::name(s.left))}, {"silent", s.left_silent}}},
            {"right", {{"state", std::string(cia402::name(s.right))}, {"silent", s.right_silent}}}}},
          {"bad_commands", bad_commands},
          {"loop", loop.to_json()}};
}

bool write_devices(const std::filesystem::path& path, const hil::HilSimulator& sim, std::string& error) {
  const std::filesystem::path tmp = path.string() + ".tmp";
  {
    std::ofstream out(tmp);
    out << "# Written by nbvscout-sim: where the emulated robot's devices are, under the\n"
           "# keys of config/sick.yaml and config/base.yaml.\n"
        << "sick:\n  device: " << (sim.link_path().empty() ? sim.slave_path() : sim.link_path()) << "\n"
        << "can:\n  backend: " << sim.backend() << "\n  interface: " << sim.interface() << "\n";
    if (!out) {
      error = "cannot write " + tmp.string();
      return false;
    }
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) {
    error = "cannot write " + path.string() + ": " + ec.message();
    return false;
  }
  return true;
}

// The program; main() adds the last-resort catch.
int run(int argc, char** argv) {
  // Signals are taken synchronously through a signalfd; block them first so
  // one arriving during start-up waits for the loop. SIGPIPE is blocked so a
  // closed stdout is a failed write, not the end of the process.
  sigset_t signals;
  sigemptyset(&signals);
  for (const int s : {SIGINT, SIGTERM, SIGUSR1, SIGPIPE}) sigaddset(&signals, s);
  if (sigprocmask(SIG_BLOCK, &signals, nullptr) != 0) return 1;
  sigdelset(&signals, SIGPIPE);

  CLI::App app{"The emulated robot of a hardware-in-the-loop run: world, LMS 200 on a pty, wheel drives on CAN"};
  std::string map_path;
  std::string start_text;
  std::string config_path = "config/sim.yaml";
  hil::HilOptions options;
  std::string devices_out;
  double duration_s = 0.0;
  double replug_after_s = -1.0;
  nbvscout::lms_emulator::FaultOptions& faults = options.lms_faults;
  bool print_config = false;
  app.add_option("--map", map_path, "floor plan: ROS map_server YAML or HouseExpo JSON (required)")
      ->check(CLI::ExistingFile);
  app.add_option("--start", start_text, "the robot's start pose x,y,yaw (m, m, rad), world frame (required)");
  app.add_flag("--print-config", print_config, "print every effective value with its unit and file, then exit");
  app.add_option("--config", config_path, "simulator configuration")->capture_default_str()->check(CLI::ExistingFile);
  app.add_option("--speed-up", options.speed_up, "motion runs this many times faster than the wall clock")
      ->capture_default_str()
      ->check(CLI::Range(0.01, 100.0));
  app.add_option("--link", options.link,
                 "path the LMS pty is linked at (default: the onboard sick config's sick.device)");
  app.add_option("--backend", options.backend, "CAN backend: socketcan, virtual or auto (default: the base config's)")
      ->check(CLI::IsMember({"socketcan", "virtual", "auto"}));
  app.add_option("--interface", options.interface,
                 "SocketCAN interface or virtual bus name (default: the base config's)");
  app.add_option("--devices-out", devices_out, "write the pty link and the bus as YAML (onboard config keys) here");
  app.add_option("--duration", duration_s, "stop after this many seconds (0: until a signal or quit)")
      ->check(CLI::NonNegativeNumber);
  app.add_option("--ber", faults.bit_error_rate, "LMS wire: bit error rate, both directions")
      ->check(CLI::Range(0.0, 0.5));
  app.add_option("--drop", faults.drop_rate, "LMS wire: probability a byte to the host is lost")
      ->check(CLI::Range(0.0, 1.0));
  app.add_option("--stall-prob", faults.stall_probability, "LMS wire: probability it stalls before a scan")
      ->check(CLI::Range(0.0, 1.0));
  app.add_option("--stall-s", faults.stall_s, "LMS wire: stall length (s)")->capture_default_str();
  app.add_option("--garbage-per-s", faults.garbage_per_s, "LMS wire: garbage bursts per second");
  app.add_option("--garbage-bytes", faults.garbage_bytes, "LMS wire: bytes per garbage burst")->capture_default_str();
  app.add_option("--unplug-at", faults.unplug_at_s, "LMS: unplug this long after start (s)");
  app.add_option("--unplug-every", faults.unplug_every_s, "LMS: then unplug again this often (s)");
  app.add_option("--replug-after", replug_after_s,
                 "LMS: an unplugged sensor is away this long (s; default lms.replug_after_s)");
  app.add_option("--lms-seed", faults.seed, "seed of the LMS wire fault generator")->capture_default_str();
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);  // prints the help or the error
    return code == 0 ? 0 : 2;
  }

  const auto fail = [](int status, const std::string& what) {
    std::fprintf(stderr, "nbvscout-sim: %s\n", what.c_str());
    return status;
  };
  std::string error;
  if (print_config) {
    nbvscout::yaml_config::Origins origins;
    const auto config = hil::load_sim_config(config_path, error, &origins);
    if (!config) return fail(2, error);
    hil::print_sim_config(std::cout, *config, origins);
    return std::cout.flush() ? 0 : 1;
  }
  if (map_path.empty()) return fail(2, "--map is required");
  if (start_text.empty()) return fail(2, "--start is required");
  if (!parse_pose(start_text, options.start)) return fail(2, "--start must be x,y,yaw (m, m, rad)");
  auto config = hil::load_sim_config(config_path, error);
  if (!config) return fail(2, error);
  options.config = *config;
  faults.replug_after_s = replug_after_s > 0.0 ? replug_after_s : config->lms_replug_after_s;
  if (options.link.empty()) {
    const auto sick = nbvscout::sensor_server::load_sick_config(config->sick_config.string(), error);
    if (!sick) return fail(2, error);
    options.link = sick->driver.device;
  }
  if (!nbvscout::hal::serial::PtyDevice::link_path_usable(options.link, error)) return fail(2, "--link: " + error);
  if (options.backend.empty() || options.interface.empty()) {
    nbvscout::base::LoadedBaseConfig base;
    if (error = nbvscout::base::load_base_config(config->base_config.string(), base); !error.empty()) {
      return fail(2, error);
    }
    if (options.backend.empty()) options.backend = base.can.backend;
    if (options.interface.empty()) options.interface = base.can.interface;
  }
  auto plan = nbvscout::world::FloorPlan::load(map_path, config->world.map, error);
  if (!plan) return fail(2, error);

  hil::HilSimulator sim(*plan);
  if (!sim.open(options, monotonic_ns(), error)) return fail(1, error);
  const int signal_fd = signalfd(-1, &signals, SFD_NONBLOCK | SFD_CLOEXEC);
  if (signal_fd < 0) return fail(1, "signalfd failed");
  if (!devices_out.empty() && !write_devices(devices_out, sim, error)) return fail(1, error);
  const std::int64_t start_ns = monotonic_ns();
  emit({{"type", "started"},
        {"link", sim.link_path()},
        {"slave", sim.slave_path()},
        {"backend", sim.backend()},
        {"interface", sim.interface()},
        {"map", map_path},
        {"free_area_m2", plan->free_area_m2()},
        {"start", pose_json(options.start)},
        {"speed_up", options.speed_up},
        {"robot_radius_m", config->world.robot_radius_m}});

  const auto report_ns = static_cast<std::int64_t>(std::llround(config->report_period_s * 1e9));
  std::int64_t next_report = start_ns;
  std::uint64_t bad_commands = 0;
  LoopStats loop;
  std::string input;
  bool stdin_open = true;
  std::string reason;
  while (reason.empty()) {
    const std::int64_t now = monotonic_ns();
    loop.pass(now);
    std::int64_t due = sim.step(now);
    while (const auto c = sim.take_collision()) {
      emit({{"type", "collision"},
            {"t", c->t_s},
            {"x", c->pose.x},
            {"y", c->pose.y},
            {"yaw", c->pose.theta},
            {"count", c->count}});
    }
    if (now >= next_report) {
      emit(state_json(sim.state(now), bad_commands, loop));
      next_report += report_ns;
      if (next_report <= now) next_report = now + report_ns;
    }
    if (duration_s > 0.0 && static_cast<double>(now - start_ns) * 1e-9 >= duration_s) {
      reason = "duration";
      break;
    }
    due = std::min(due, next_report);
    pollfd fds[4];
    nfds_t n = 0;
    fds[n++] = {signal_fd, POLLIN, 0};
    const nfds_t stdin_at = n;
    if (stdin_open) fds[n++] = {STDIN_FILENO, POLLIN, 0};
    if (sim.pty_fd() >= 0) fds[n++] = {sim.pty_fd(), POLLIN, 0};
    if (sim.bus_fd() >= 0) fds[n++] = {sim.bus_fd(), POLLIN, 0};
    const std::int64_t wait = std::max<std::int64_t>(0, due - monotonic_ns());
    const timespec timeout{static_cast<time_t>(wait / 1'000'000'000), static_cast<long>(wait % 1'000'000'000)};
    if (::ppoll(fds, n, &timeout, nullptr) <= 0) continue;

    if ((fds[0].revents & POLLIN) != 0) {
      signalfd_siginfo info{};
      while (::read(signal_fd, &info, sizeof info) == static_cast<ssize_t>(sizeof info)) {
        if (info.ssi_signo == SIGUSR1) {
          sim.apply({hil::SimCommand::Verb::kUnplugLms, hil::SimCommand::Drives::kNone});
        } else {
          reason = info.ssi_signo == SIGINT ? "SIGINT" : "SIGTERM";
        }
      }
    }
    if (stdin_open && (fds[stdin_at].revents & (POLLIN | POLLHUP | POLLERR)) != 0) {
      char buffer[512];
      const ssize_t got = ::read(STDIN_FILENO, buffer, sizeof buffer);
      if (got <= 0) {
        stdin_open = false;
      } else {
        input.append(buffer, static_cast<std::size_t>(got));
      }
      for (std::size_t eol = input.find('\n'); eol != std::string::npos && reason.empty(); eol = input.find('\n')) {
        const std::string line = input.substr(0, eol);
        input.erase(0, eol + 1);
        const auto command = hil::parse_sim_command(line, error);
        if (!command) {
          if (!error.empty()) {
            ++bad_commands;
            std::fprintf(stderr, "nbvscout-sim: %s\n", error.c_str());
          }
          continue;
        }
        if (command->verb == hil::SimCommand::Verb::kQuit) {
          reason = "quit";
        } else if (command->verb == hil::SimCommand::Verb::kState) {
          emit(state_json(sim.state(monotonic_ns()), bad_commands, loop));
        } else {
          sim.apply(*command);
        }
      }
    }
  }

  const std::int64_t end = monotonic_ns();
  const hil::HilState s = sim.state(end);
  const auto& w = sim.wire_counters();
  const auto& d = sim.lms_counters();
  const auto& b = sim.bus_counters();
  const int status = s.collisions > 0 ? 3 : 0;
  emit({{"type", "stopped"},
        {"t", s.t_s},
        {"reason", reason},
        {"pose", pose_json(s.pose)},
        {"odometer_m", s.odometer_m},
        {"collisions", s.collisions},
        {"bad_commands", bad_commands},
        {"loop", loop.to_json()},
        {"lms",
         {{"scans_cast", s.scans_cast},
          {"scan_telegrams_sent", w.scan_telegrams_sent},
          {"scan_telegrams_damaged", w.scan_telegrams_damaged},
          {"bytes_sent", w.bytes_sent},
          {"lost_bytes", w.lost_bytes},
          {"unplugs", w.unplugs},
          {"requests", d.requests},
          {"naks", d.naks},
          {"baud_changes", d.baud_changes},
          {"scans_not_sent", d.scans_not_sent}}},
        {"can",
         {{"rx_frames", sim.node().rx_frames()},
          {"tx_frames", sim.node().tx_frames()},
          {"tx_failures", sim.node().tx_failures()},
          {"rx_dropped", b.rx_dropped},
          {"rx_errors", b.rx_errors}}},
        {"exit_status", status}});
  std::error_code ignored;
  if (!devices_out.empty()) std::filesystem::remove(devices_out, ignored);
  ::close(signal_fd);
  return status;
}

}  // namespace

int main(int argc, char** argv) {
  // No input may end the program by an exception (the inputs are checked
  // where they are read; this is the last resort): exit 1 with its message,
  // after the unwinding has closed the devices and removed the pty link.
  try {
    return run(argc, argv);
  } catch (const std::bad_alloc&) {
    std::fputs("nbvscout-sim: out of memory\n", stderr);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "nbvscout-sim: %s\n", e.what());
  }
  return 1;
}
