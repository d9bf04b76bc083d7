// nbvscout-lms-emulator: an LMS 200 on a pseudo-terminal.
//
//   nbvscout-lms-emulator --carmen LOG.gz --link /tmp/lms0 [--clock sensor|recorded]
//   nbvscout-lms-emulator --room 6x4 --pose 2,1.5,0.3 --link /tmp/lms0
// Prints the slave path on the first line of stdout, then runs until SIGINT
// or SIGTERM (or --duration), and prints its counters as one JSON line.
// SIGUSR1 unplugs the device at once (close, then reopen after --replug-after).
// The signals arrive through a signalfd (hal/os), read between two steps.
#include <CLI/CLI.hpp>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <iostream>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>

#include "hal/os/monotonic_clock.hpp"
#include "hal/os/signal_fd.hpp"
#include "hal/serial/pty_device.hpp"
#include "sim/lms_emulator/carmen_scan_source.hpp"
#include "sim/lms_emulator/lms_device.hpp"
#include "sim/lms_emulator/lms_emulator.hpp"
#include "sim/lms_emulator/raycast_scan_source.hpp"
#include "sim/lms_emulator/rectangle_room.hpp"

namespace {

bool parse_numbers(const std::string& text, char sep, std::vector<double>& out) {
  std::stringstream in(text);
  std::string item;
  while (std::getline(in, item, sep)) {
    try {
      out.push_back(std::stod(item));
    } catch (const std::logic_error&) {
      return false;
    }
  }
  return true;
}

}  // namespace

int main(int argc, char** argv) {
  namespace em = nbvscout::lms_emulator;
  CLI::App app{"An LMS 200 on a pseudo-terminal: the LMS 2xx protocol with the wire's timing"};
  std::string carmen;
  std::string room;
  std::string pose_text = "1,1,0";
  std::string link;
  em::ReplayClock clock = em::ReplayClock::kSensorRate;
  nbvscout::carmen::BearingConvention convention = nbvscout::carmen::BearingConvention::kStartAtMinus90;
  double max_range = nbvscout::carmen::kDefaultMaxValidRange;
  em::DeviceOptions device_options;
  double resolution_deg = 0.5;
  em::FaultOptions faults;
  double duration = 0.0;
  std::string trace_path;

  auto* source_group = app.add_option_group("source", "where the scans come from");
  source_group->add_option("--carmen", carmen, "replay the scans of a CARMEN log (.gz or plain)")
      ->check(CLI::ExistingFile);
  source_group->add_option("--room", room, "ray cast a rectangular room WIDTHxDEPTH (m), e.g. 6x4");
  source_group->require_option(1);
  app.add_option("--pose", pose_text, "sensor pose x,y,theta (m, m, rad) in --room");
  app.add_option("--link", link, "symlink pointing at the slave (kept across unplugs)");
  const std::map<std::string, em::ReplayClock> clocks{{"sensor", em::ReplayClock::kSensorRate},
                                                      {"recorded", em::ReplayClock::kRecorded}};
  // IsMember (a transform, so it runs first) checks and names the words; the
  // transformer then maps them to the enum (its own description and errors
  // would print the enum's bytes).
  app.add_option("--clock", clock, "CARMEN replay: next scan every sensor period, or as recorded")
      ->transform(CLI::CheckedTransformer(clocks, CLI::ignore_case).description(""))
      ->transform(CLI::IsMember(std::vector<std::string>{"sensor", "recorded"}, CLI::ignore_case))
      ->type_name("TEXT")
      ->default_str("sensor");
  const std::map<std::string, nbvscout::carmen::BearingConvention> conventions{
      {"start", nbvscout::carmen::BearingConvention::kStartAtMinus90},
      {"centred", nbvscout::carmen::BearingConvention::kCentred}};
  app.add_option("--bearing", convention, "bearing convention of 180/360-beam logs")
      ->transform(CLI::CheckedTransformer(conventions, CLI::ignore_case).description(""))
      ->transform(CLI::IsMember(std::vector<std::string>{"start", "centred"}, CLI::ignore_case))
      ->type_name("TEXT")
      ->default_str("start");
  app.add_option("--max-range", max_range, "readings at or beyond this are no echo (m)")->capture_default_str();
  app.add_option("--baud", device_options.initial_baud, "rate at start (9600 = power-on)")
      ->capture_default_str()
      ->check(CLI::IsMember({9600, 38400, 500000}));
  app.add_flag("--streaming", device_options.initially_streaming, "start already streaming (an earlier run)");
  app.add_option("--resolution", resolution_deg, "initial beam spacing (deg): 0.5 or 1")->capture_default_str();
  app.add_option("--eeprom-s", device_options.eeprom_write_s, "0x77 reply delay (s)")->capture_default_str();
  app.add_flag("--device-error", device_options.device_error, "report a device error (0x31 status, 0x32 list)");
  app.add_option("--status-byte", device_options.status_byte, "status byte ending every reply (0x10: sound)")
      ->capture_default_str();
  app.add_option("--ber", faults.bit_error_rate, "bit error rate, both directions")->check(CLI::Range(0.0, 0.5));
  app.add_option("--drop", faults.drop_rate, "probability a byte to the host is lost")->check(CLI::Range(0.0, 1.0));
  app.add_option("--stall-prob", faults.stall_probability, "probability the wire stalls before a scan")
      ->check(CLI::Range(0.0, 1.0));
  app.add_option("--stall-s", faults.stall_s, "stall length (s)")->capture_default_str();
  app.add_option("--garbage-per-s", faults.garbage_per_s, "garbage bursts per second");
  app.add_option("--garbage-bytes", faults.garbage_bytes, "bytes per garbage burst")->capture_default_str();
  app.add_option("--unplug-at", faults.unplug_at_s, "unplug this long after start (s)");
  app.add_option("--unplug-every", faults.unplug_every_s, "then unplug again this often (s)");
  app.add_option("--replug-after", faults.replug_after_s, "the device is away this long (s)")->capture_default_str();
  app.add_option("--seed", faults.seed, "seed of the fault generator")->capture_default_str();
  app.add_option("--duration", duration, "stop after this long (s, 0: until a signal)");
  app.add_option("--trace", trace_path,
                 "at exit, write 'telegram last_byte_ns' (CLOCK_MONOTONIC) per scan telegram sent");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;  // prints the help or the error
  }

  if (resolution_deg != 0.5 && resolution_deg != 1.0) {
    std::cerr << "nbvscout-lms-emulator: --resolution must be 0.5 or 1\n";
    return 2;
  }
  device_options.resolution_cdeg = resolution_deg == 0.5 ? 50 : 100;

  std::unique_ptr<em::ScanSource> source;
  std::unique_ptr<em::RectangleRoom> world;
  if (!carmen.empty()) {
    auto replay = std::make_unique<em::CarmenScanSource>(carmen, clock, convention, max_range);
    if (!replay->ok()) {
      std::cerr << "nbvscout-lms-emulator: " << replay->error() << "\n";
      return 1;
    }
    source = std::move(replay);
  } else {
    std::vector<double> size;
    std::vector<double> pose;
    if (!parse_numbers(room, 'x', size) || size.size() != 2 || size[0] <= 0 || size[1] <= 0 ||
        !parse_numbers(pose_text, ',', pose) || pose.size() != 3) {
      std::cerr << "nbvscout-lms-emulator: --room WIDTHxDEPTH and --pose x,y,theta\n";
      return 2;
    }
    world = std::make_unique<em::RectangleRoom>(size[0], size[1]);
    source = std::make_unique<em::RaycastScanSource>(*world, nbvscout::core::Pose2{pose[0], pose[1], pose[2]}, max_range);
  }

  std::string error;
  if (!nbvscout::hal::serial::PtyDevice::link_path_usable(link, error)) {
    std::cerr << "nbvscout-lms-emulator: --link: " << error << "\n";
    return 2;
  }
  nbvscout::hal::serial::PtyDevice pty;
  if (!pty.open(link, error)) {
    std::cerr << "nbvscout-lms-emulator: " << error << "\n";
    return 1;
  }
  std::cout << pty.slave_path() << std::endl;
  em::LmsDevice device(device_options);
  em::LmsEmulator emulator(pty, device, *source, faults);
  emulator.record_trace(!trace_path.empty());
  nbvscout::hal::os::SignalFd signals;
  if (signals.open({SIGINT, SIGTERM, SIGUSR1}) != nbvscout::hal::os::SignalFd::Status::kOk) {
    std::cerr << "nbvscout-lms-emulator: signalfd: " << std::strerror(signals.last_error()) << "\n";
    return 1;
  }
  const std::int64_t end_ns =
      duration > 0.0 ? nbvscout::hal::os::now_ns() + static_cast<std::int64_t>(duration * 1e9) : 0;
  bool stop = false;
  while (!stop) {
    int sig = 0;
    while (signals.read(sig) == nbvscout::hal::os::SignalFd::Status::kOk && sig != 0) {
      if (sig == SIGUSR1) {
        emulator.unplug(emulator.now_s());
      } else {
        stop = true;
      }
    }
    if (end_ns != 0 && nbvscout::hal::os::now_ns() >= end_ns) stop = true;
    if (!stop) emulator.run_once();
  }

  if (!trace_path.empty()) {
    std::FILE* f = std::fopen(trace_path.c_str(), "w");
    if (f == nullptr) {
      std::cerr << "nbvscout-lms-emulator: cannot write " << trace_path << "\n";
    } else {
      for (const auto& e : emulator.trace()) {
        std::fprintf(f, "%llu %lld\n", static_cast<unsigned long long>(e.telegram), static_cast<long long>(e.last_byte_ns));
      }
      std::fclose(f);
    }
  }
  const auto& w = emulator.counters();
  const auto& d = device.counters();
  std::cout << nlohmann::json{{"scan_telegrams_sent", w.scan_telegrams_sent},
                              {"scan_telegrams_damaged", w.scan_telegrams_damaged},
                              {"bytes_sent", w.bytes_sent},
                              {"bit_errors", w.bit_errors},
                              {"dropped_bytes", w.dropped_bytes},
                              {"garbled_bytes", w.garbled_bytes},
                              {"garbage_bursts", w.garbage_bursts},
                              {"stalls", w.stalls},
                              {"unplugs", w.unplugs},
                              {"lost_bytes", w.lost_bytes},
                              {"requests", d.requests},
                              {"naks", d.naks},
                              {"scans_not_sent", d.scans_not_sent},
                              {"baud_changes", d.baud_changes},
                              {"config_writes", d.config_writes},
                              {"baud", device.baud()},
                              {"streaming", device.streaming()}}
                   .dump()
            << std::endl;
  return 0;
}
