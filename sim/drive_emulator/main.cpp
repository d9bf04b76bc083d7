// nbvscout-drive-emulator: two CiA 402 wheel drives on a CAN bus (SocketCAN
// or the virtual bus), for running the onboard base controller without the
// robot. The bus and the kinematics come from the base config file; slip,
// encoder noise and the seed from options. It prints the ground-truth pose
// as one JSON object per line on stdout (--pose-rate Hz) for the world
// simulator, and takes commands on stdin, one per line:
//   fault left|right    the drive faults (EMCY 0x5530, CiA 402 fault reaction)
//   silent left|right   the drive stops transmitting (heartbeats, PDOs, SDO replies)
//   resume left|right   it transmits again
//   quit
#include <poll.h>
#include <time.h>
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <cstdio>
#include <iostream>
#include <memory>
#include <sstream>
#include <string>

#include "hal/can/socket_can_bus.hpp"
#include "hal/can/virtual_can_bus.hpp"
#include "onboard/base/base_config_loader.hpp"
#include "sim/drive_emulator/emulator_node.hpp"

namespace {

std::int64_t monotonic_ns() {
  timespec ts{};
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return static_cast<std::int64_t>(ts.tv_sec) * 1'000'000'000 + ts.tv_nsec;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Two CiA 402 wheel drives on a CAN bus, with ground truth"};
  std::string config_path;
  std::string backend;
  std::string interface;
  nbvscout::drive_emulator::DriveEmulatorOptions options;
  double pose_rate_hz = 10.0;
  double duration_s = 0.0;
  app.add_option("--config", config_path, "base config YAML (config/base.yaml)")->required();
  app.add_option("--backend", backend, "override can.backend: socketcan or virtual");
  app.add_option("--interface", interface, "override can.interface");
  app.add_option("--slip-left", options.slip_left, "left wheel slip, fraction 0..1")->check(CLI::Range(0.0, 1.0));
  app.add_option("--slip-right", options.slip_right, "right wheel slip, fraction 0..1")->check(CLI::Range(0.0, 1.0));
  app.add_option("--encoder-noise", options.encoder_noise_counts, "encoder noise, counts (std dev)")
      ->check(CLI::NonNegativeNumber);
  app.add_option("--seed", options.seed, "noise seed");
  app.add_option("--pose-rate", pose_rate_hz, "ground-truth pose lines per second (0: none)")
      ->check(CLI::NonNegativeNumber);
  app.add_option("--duration", duration_s, "run this many seconds (0: until quit)")->check(CLI::NonNegativeNumber);
  CLI11_PARSE(app, argc, argv);

  nbvscout::base::LoadedBaseConfig loaded;
  if (const std::string e = nbvscout::base::load_base_config(config_path, loaded); !e.empty()) {
    std::fprintf(stderr, "nbvscout-drive-emulator: %s\n", e.c_str());
    return 2;
  }
  if (!backend.empty()) loaded.can.backend = backend;
  if (!interface.empty()) loaded.can.interface = interface;
  options.base = loaded.base;

  std::unique_ptr<nbvscout::hal::can::CanBus> bus;
  if (loaded.can.backend == "socketcan") {
    auto s = std::make_unique<nbvscout::hal::can::SocketCanBus>();
    const auto r = s->open(loaded.can.interface, {});
    if (r != nbvscout::hal::can::SocketCanBus::OpenStatus::kOk) {
      std::fprintf(stderr, "nbvscout-drive-emulator: %s: %s\n", loaded.can.interface.c_str(),
                   nbvscout::hal::can::describe(r));
      return 1;
    }
    bus = std::move(s);
  } else if (loaded.can.backend == "virtual") {
    auto v = std::make_unique<nbvscout::hal::can::VirtualCanBus>();
    const auto r = v->open(loaded.can.interface, {});
    if (r != nbvscout::hal::can::VirtualCanBus::OpenStatus::kOk) {
      std::fprintf(stderr, "nbvscout-drive-emulator: %s: %s\n", loaded.can.interface.c_str(),
                   nbvscout::hal::can::describe(r));
      return 1;
    }
    bus = std::move(v);
  } else {
    std::fprintf(stderr, "nbvscout-drive-emulator: unknown backend %s\n", loaded.can.backend.c_str());
    return 2;
  }

  nbvscout::drive_emulator::DriveEmulator emulator(options);
  nbvscout::drive_emulator::EmulatorNode node(*bus, emulator);
  const std::int64_t start = monotonic_ns();
  node.power_on(start);
  const std::int64_t pose_period = pose_rate_hz > 0.0 ? static_cast<std::int64_t>(1e9 / pose_rate_hz) : 0;
  std::int64_t next_pose = start;
  std::string pending_input;
  bool stdin_open = true;

  for (;;) {
    pollfd fds[2] = {{bus->poll_fd(), POLLIN, 0}, {STDIN_FILENO, POLLIN, 0}};
    (void)::poll(fds, stdin_open ? 2 : 1, 1);
    const std::int64_t now = monotonic_ns();
    node.pump(now);
    if (stdin_open && (fds[1].revents & (POLLIN | POLLHUP)) != 0) {
      char buffer[256];
      const ssize_t n = ::read(STDIN_FILENO, buffer, sizeof(buffer));
      if (n <= 0) {
        stdin_open = false;
      } else {
        pending_input.append(buffer, static_cast<std::size_t>(n));
      }
      std::size_t eol;
      while ((eol = pending_input.find('\n')) != std::string::npos) {
        std::istringstream line(pending_input.substr(0, eol));
        pending_input.erase(0, eol + 1);
        std::string verb;
        std::string side;
        line >> verb >> side;
        if (verb == "quit") return 0;
        const auto s = side == "left" ? nbvscout::drive_emulator::DriveEmulator::Side::kLeft
                                      : nbvscout::drive_emulator::DriveEmulator::Side::kRight;
        if ((side != "left" && side != "right") || (verb != "fault" && verb != "silent" && verb != "resume")) {
          std::fprintf(stderr, "nbvscout-drive-emulator: unknown command '%s %s'\n", verb.c_str(), side.c_str());
          continue;
        }
        nbvscout::drive_emulator::EmulatedDrive& d = emulator.drive(s);
        if (verb == "fault") {
          nbvscout::drive_emulator::EmulatedDrive::Frames out;
          d.inject_fault(0x5530, out);
          for (const auto& f : out) (void)bus->send(f);
        } else {
          d.set_silent(verb == "silent");
        }
      }
    }
    if (pose_period > 0 && now >= next_pose) {
      const auto& p = emulator.ground_truth();
      std::printf("{\"t\":%.6f,\"x\":%.6f,\"y\":%.6f,\"theta\":%.6f}\n", static_cast<double>(now - start) * 1e-9,
                  p.x, p.y, p.theta);
      std::fflush(stdout);
      next_pose += pose_period;
    }
    if (duration_s > 0.0 && static_cast<double>(now - start) * 1e-9 >= duration_s) return 0;
  }
}
