// OnboardRig: everything nbvscout-onboard talks to, for real, around a loop
// under test: the nbvscout-lms-emulator program on a real pseudo-terminal,
// the two wheel drives on a virtual CAN bus (the nbvscout-drive-emulator
// program, or sim::DriveEmulator on a thread of this process when a test
// must see the ground truth), and the base's end of the radio link
// (link::LinkServer over real loopback TCP, on a thread). It writes a
// robot.yaml that composes the shipped config/ files with the rig's device
// paths, bus name, port and key file, so the loop reads its configuration
// as the program does. Test tooling: allocates freely, on its own threads.
#pragma once

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <spawn.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <deque>
#include <filesystem>
#include <fstream>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "hal/can/virtual_can_bus.hpp"
#include "hal/net/link_server_driver.hpp"
#include "hal/net/socket_address.hpp"
#include "hal/os/monotonic_clock.hpp"
#include "offboard_link/link_server.hpp"
#include "onboard/base/base_config_loader.hpp"
#include "sim/drive_emulator/emulator_node.hpp"
#include "sim/lms_emulator/emulator_process.hpp"

extern char** environ;

namespace nbvscout::onboard_test {

namespace fs = std::filesystem;

inline const std::string kKeyHex = "00112233445566778899aabbccddeeff00112233445566778899aabbccddeeff";

// A child process with stdout (and optionally stderr) captured.
class Child {
 public:
  Child() = default;
  Child(const Child&) = delete;
  Child& operator=(const Child&) = delete;
  ~Child() { stop(SIGKILL); }

  bool start(const std::vector<std::string>& args, bool capture_stderr = false) {
    int out[2];
    int in[2];
    if (::pipe(out) != 0 || ::pipe(in) != 0) return false;
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_adddup2(&actions, out[1], STDOUT_FILENO);
    if (capture_stderr) posix_spawn_file_actions_adddup2(&actions, out[1], STDERR_FILENO);
    posix_spawn_file_actions_adddup2(&actions, in[0], STDIN_FILENO);
    posix_spawn_file_actions_addclose(&actions, out[0]);
    posix_spawn_file_actions_addclose(&actions, in[1]);
    std::vector<char*> argv;
    std::vector<std::string> copy = args;
    for (std::string& a : copy) argv.push_back(a.data());
    argv.push_back(nullptr);
    const int rc = ::posix_spawn(&pid_, argv[0], &actions, nullptr, argv.data(), environ);
    posix_spawn_file_actions_destroy(&actions);
    ::close(out[1]);
    ::close(in[0]);
    out_ = out[0];
    in_ = in[1];
    ::fcntl(out_, F_SETFL, O_NONBLOCK);
    if (rc != 0) pid_ = -1;
    return pid_ > 0;
  }
  void say(const std::string& line) {
    if (in_ >= 0) (void)!::write(in_, line.data(), line.size());
  }
  void signal(int s) {
    if (pid_ > 0) ::kill(pid_, s);
  }
  // Exit status if it has ended (waits up to timeout_s), else nullopt.
  std::optional<int> wait(double timeout_s) {
    if (pid_ <= 0) return status_;
    const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
    do {
      collect();
      int st = 0;
      if (::waitpid(pid_, &st, WNOHANG) == pid_) {
        pid_ = -1;
        status_ = WIFEXITED(st) ? WEXITSTATUS(st) : 128 + WTERMSIG(st);
        collect();
        return status_;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(2));
    } while (std::chrono::steady_clock::now() < end);
    return std::nullopt;
  }
  void stop(int s = SIGTERM) {
    if (pid_ > 0) {
      ::kill(pid_, s);
      if (!wait(5.0)) {
        ::kill(pid_, SIGKILL);
        (void)wait(5.0);
      }
    }
    if (out_ >= 0) ::close(out_);
    if (in_ >= 0) ::close(in_);
    out_ = in_ = -1;
  }
  const std::string& output() {
    collect();
    return output_;
  }
  [[nodiscard]] pid_t pid() const { return pid_; }

 private:
  void collect() {
    char b[4096];
    ssize_t n;
    while (out_ >= 0 && (n = ::read(out_, b, sizeof b)) > 0) output_.append(b, static_cast<std::size_t>(n));
  }
  pid_t pid_ = -1;
  int out_ = -1;
  int in_ = -1;
  std::optional<int> status_;
  std::string output_;
};

// The base's end of the link on loopback, serviced on its own thread.
class LinkBase {
 public:
  struct Model {
    std::uint32_t seq = 0;
    double stamp_s = 0.0;
    link::Pose2 pose;
    std::uint16_t polylines = 0;
    std::uint16_t vertices = 0;
    double fov_rad = 0.0;
    double max_range_m = 0.0;
  };

  LinkBase() : key_(parse_key()), server_(key_, link::LinkServerConfig{}, 0xBA5E), driver_(server_) {}
  ~LinkBase() { stop(); }

  bool start() {
    if (driver_.listen(*net::SocketAddress::parse("127.0.0.1", 0)) != net::NetStatus::kOk) return false;
    thread_ = std::thread([this] { run(); });
    return true;
  }
  void stop() {
    running_ = false;
    if (thread_.joinable()) thread_.join();
  }
  [[nodiscard]] std::uint16_t port() const { return driver_.port(); }

  // Cuts every connection with a TCP reset, as a crashing base would.
  void abort_connections() { abort_ = true; }

  bool send(link::Command c) {
    std::lock_guard<std::mutex> lock(mutex_);
    outbox_.push_back(c);
    return true;
  }
  [[nodiscard]] bool connected() const { return connected_.load(); }
  std::vector<Model> models() {
    std::lock_guard<std::mutex> lock(mutex_);
    return models_;
  }
  std::size_t model_count() {
    std::lock_guard<std::mutex> lock(mutex_);
    return models_.size();
  }
  std::optional<link::Status> last_status() {
    std::lock_guard<std::mutex> lock(mutex_);
    return status_;
  }
  std::vector<link::Ack> acks() {
    std::lock_guard<std::mutex> lock(mutex_);
    return acks_;
  }
  std::size_t raw_scans() {
    std::lock_guard<std::mutex> lock(mutex_);
    return raw_scans_;
  }
  link::LinkServer::Counters counters() {
    std::lock_guard<std::mutex> lock(mutex_);
    return counters_;
  }

 private:
  static link::LinkKey parse_key() {
    link::LinkKey k;
    (void)k.parse_hex(kKeyHex);
    return k;
  }
  void run() {
    while (running_) {
      driver_.run_once(std::chrono::milliseconds(5), link::LinkClock::now());
      if (abort_.exchange(false)) driver_.abort_all();
      std::lock_guard<std::mutex> lock(mutex_);
      connected_ = server_.robot_connected();
      while (!outbox_.empty() && server_.robot_connected()) {
        link::Command c = outbox_.front();
        if (!server_.send_command(c)) break;
        outbox_.pop_front();
      }
      while (auto m = server_.pop_model()) {
        models_.push_back(Model{m->model_seq, m->stamp_s, m->odometry, m->polyline_count, m->vertex_count,
                                m->sensor.fov_rad, m->sensor.max_range_m});
      }
      while (auto s = server_.pop_status()) status_ = *s;
      while (auto a = server_.pop_command_ack()) acks_.push_back(*a);
      while (auto r = server_.pop_raw_scan()) ++raw_scans_;
      counters_ = server_.counters();
    }
  }

  link::LinkKey key_;
  link::LinkServer server_;
  net::LinkServerDriver driver_;
  std::thread thread_;
  std::atomic<bool> running_{true};
  std::atomic<bool> connected_{false};
  std::atomic<bool> abort_{false};
  std::mutex mutex_;
  std::deque<link::Command> outbox_;
  std::vector<Model> models_;
  std::optional<link::Status> status_;
  std::vector<link::Ack> acks_;
  std::size_t raw_scans_ = 0;
  link::LinkServer::Counters counters_{};
};

// The two wheel drives on the virtual bus, pumped at 1 kHz on a thread.
class DrivesThread {
 public:
  ~DrivesThread() { stop(); }
  bool start(const std::string& bus_name, const base::BaseConfig& config) {
    if (bus_.open(bus_name, {}) != hal::VirtualCanBus::OpenStatus::kOk) return false;
    sim::DriveEmulatorOptions o;
    o.base = config;
    emulator_ = std::make_unique<sim::DriveEmulator>(o);
    node_ = std::make_unique<sim::EmulatorNode>(bus_, *emulator_);
    node_->power_on(hal::os::now_ns());
    thread_ = std::thread([this] {
      while (running_) {
        pollfd p{bus_.poll_fd(), POLLIN, 0};
        (void)::poll(&p, 1, 1);
        std::lock_guard<std::mutex> lock(mutex_);
        node_->pump(hal::os::now_ns());
        truth_ = emulator_->ground_truth();
        twist_ = emulator_->ground_truth_twist();
      }
    });
    return true;
  }
  void stop() {
    running_ = false;
    if (thread_.joinable()) thread_.join();
  }
  base::Pose2D truth() {
    std::lock_guard<std::mutex> lock(mutex_);
    return truth_;
  }
  base::Twist2D twist() {
    std::lock_guard<std::mutex> lock(mutex_);
    return twist_;
  }
  std::uint64_t frames_received() {
    std::lock_guard<std::mutex> lock(mutex_);
    return node_->rx_frames();
  }

 private:
  hal::VirtualCanBus bus_;
  std::unique_ptr<sim::DriveEmulator> emulator_;
  std::unique_ptr<sim::EmulatorNode> node_;
  std::thread thread_;
  std::atomic<bool> running_{true};
  std::mutex mutex_;
  base::Pose2D truth_{};
  base::Twist2D twist_{};
};

struct RigOptions {
  std::vector<std::string> lms_args{"--room", "6x4", "--pose", "2,1.5,0.3"};
  bool drives_in_process = true;   // else the nbvscout-drive-emulator program
  std::string extra_runtime;       // YAML lines added under runtime:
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
        << "sensing:\n  max_range_m: 8.0\nruntime:\n  tick_period_s: 0.005\n  sched_fifo: "
        << (o.sched_fifo ? "true" : "false") << "\n  sched_priority: 50\n  cpu: " << o.cpu << "\n  mlockall: false\n"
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
