// OnboardRig: everything nbvscout-onboard talks to, for real, around a loop
// under test: the nbvscout-lms-emulator program on a real pseudo-terminal,
// the two wheel drives on a virtual CAN bus (the nbvscout-drive-emulator
// program, or drive_emulator::DriveEmulator on a thread of this process when a test
// must see the ground truth), and the base's end of the radio link
// (link::LinkServer over real loopback TCP, on a thread). It writes a
// robot.yaml that composes the shipped config/ files with the rig's device
// paths, bus name, port, key file and lock directory (the rig's temporary
// directory), so the loop reads its configuration as the program does. Test tooling: allocates freely, on its own threads.
#pragma once

#include <sys/stat.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <functional>
#include <string>
#include <vector>

#include "onboard/base/base_config_loader.hpp"
#include "sim/lms_emulator/emulator_process.hpp"
#include "tests/support/child_process.hpp"
#include "tests/onboard/app/drives_thread.hpp"
#include "tests/onboard/app/link_base.hpp"

namespace nbvscout::onboard_test {

namespace fs = std::filesystem;

struct RigOptions {
  std::vector<std::string> lms_args{"--room", "6x4", "--pose", "2,1.5,0.3"};
  bool drives_in_process = true;   // else the nbvscout-drive-emulator program
  std::string extra_runtime;       // YAML lines added under runtime: (keys the rig does not write)
  std::size_t scan_queue = 8;      // runtime.scan_queue
  bool sched_fifo = false;         // runtime.sched_fifo (priority 50)
  int cpu = -1;                    // runtime.cpu
  std::string extra_sick;          // YAML lines added under sick: (beside file:)
};

class OnboardRig {
 public:
  ~OnboardRig() {
    lms.stop();
    drives.stop();
    drive_program.stop();
    link_base.stop();
    std::error_code ec;
    if (!dir_.empty()) fs::remove_all(dir_, ec);
  }

  bool start(const RigOptions& o, std::string& error) {
    char tmpl[] = "/tmp/nbv-onboard-XXXXXX";
    if (::mkdtemp(tmpl) == nullptr) {
      error = "mkdtemp failed";
      return false;
    }
    dir_ = tmpl;
    bus_ = "nbv-test-" + std::to_string(::getpid()) + "-" + fs::path(dir_).filename().string();
    const fs::path key = fs::path(dir_) / "link.key";
    {
      std::ofstream(key) << kKeyHex << "\n";
    }
    ::chmod(key.c_str(), 0600);
    if (!link_base.start()) {
      error = "the link base cannot listen";
      return false;
    }
    const fs::path lms_link = fs::path(dir_) / "lms";
    const std::string src = NBVSCOUT_SOURCE_DIR;
    config_ = (fs::path(dir_) / "robot.yaml").string();
    {
      std::ofstream y(config_);
      y << "sick:\n  file: " << src << "/config/sick.yaml\n  sick:\n    device: " << lms_link.string() << "\n"
        << o.extra_sick << "base:\n  file: " << src << "/config/base.yaml\n  can:\n    backend: virtual\n"
        << "    interface: " << bus_ << "\n  control:\n    command_timeout_s: 1.0\n"
        << "link:\n  file: " << src << "/config/link.yaml\n  link:\n    server_host: 127.0.0.1\n"
        << "    server_port: " << link_base.port() << "\n    key_file: " << key.string() << "\n"
        << "sensing:\n  file: " << src << "/config/sensing.yaml\n"
        << "protective_stop:\n  file: " << src << "/config/protective_stop.yaml\n"
        << "runtime:\n  tick_period_s: 0.005\n  sched_fifo: " << (o.sched_fifo ? "true" : "false")
        << "\n  sched_priority: 50\n  cpu: " << o.cpu << "\n  mlockall: false\n  scan_queue: " << o.scan_queue
        << "\n  stop_timeout_s: 2.0\n  view_settle_s: 0.2\n  lock_dir: " << dir_ << "\n"
        << o.extra_runtime;
    }
    base::LoadedBaseConfig base_config;
    if (const std::string e = base::load_base_config(src + "/config/base.yaml", base_config); !e.empty()) {
      error = e;
      return false;
    }
    if (o.drives_in_process) {
      if (!drives.start(bus_, base_config.base)) {
        error = "cannot join the virtual bus " + bus_;
        return false;
      }
    } else {
      if (!drive_program.start({NBVSCOUT_DRIVE_EMULATOR, "--config", src + "/config/base.yaml", "--backend",
                                "virtual", "--interface", bus_, "--pose-rate", "0"})) {
        error = "cannot start the drive emulator";
        return false;
      }
    }
    return lms.start(NBVSCOUT_LMS_EMULATOR, lms_link.string(), o.lms_args, error);
  }

  [[nodiscard]] const std::string& config_path() const { return config_; }
  [[nodiscard]] const std::string& bus() const { return bus_; }
  [[nodiscard]] const std::string& dir() const { return dir_; }

  lms_emulator::EmulatorProcess lms;
  DrivesThread drives;
  Child drive_program;
  LinkBase link_base;

 private:
  std::string dir_;
  std::string bus_;
  std::string config_;
};

// Steps `step` until `done` or timeout_s; false on timeout.
inline bool run_until(const std::function<void()>& step, const std::function<bool()>& done, double timeout_s) {
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  while (std::chrono::steady_clock::now() < end) {
    step();
    if (done()) return true;
  }
  return done();
}

}  // namespace nbvscout::onboard_test
