// nbvscout-drive-emulator as a separate process on the virtual bus: the base
// controller in this process brings its drives up and drives, the emulator's
// ground-truth pose lines show the motion, and a "silent right" command on
// its stdin makes the controller see a heartbeat loss.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#include <cstdio>
#include <string>
#include <vector>

#include "hal/can/virtual_can_bus.hpp"
#include "onboard/base/base_loop.hpp"

extern char** environ;

namespace nbvscout::test {
namespace {

std::int64_t monotonic_ns() {
  timespec ts{};
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return static_cast<std::int64_t>(ts.tv_sec) * 1'000'000'000 + ts.tv_nsec;
}

class EmulatorProcess {
 public:
  explicit EmulatorProcess(const std::vector<std::string>& args) {
    int in[2];
    int out[2];
    if (::pipe(in) != 0 || ::pipe(out) != 0) return;
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_adddup2(&actions, in[0], STDIN_FILENO);
    posix_spawn_file_actions_adddup2(&actions, out[1], STDOUT_FILENO);
    posix_spawn_file_actions_addclose(&actions, in[1]);
    posix_spawn_file_actions_addclose(&actions, out[0]);
    std::vector<char*> argv;
    for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    if (posix_spawn(&pid_, argv[0], &actions, nullptr, argv.data(), environ) != 0) pid_ = -1;
    posix_spawn_file_actions_destroy(&actions);
    ::close(in[0]);
    ::close(out[1]);
    stdin_ = in[1];
    stdout_ = out[0];
    ::fcntl(stdout_, F_SETFL, O_NONBLOCK);
  }
  ~EmulatorProcess() {
    if (stdin_ >= 0) ::close(stdin_);
    if (pid_ > 0) {
      ::kill(pid_, SIGTERM);
      ::waitpid(pid_, nullptr, 0);
    }
    if (stdout_ >= 0) ::close(stdout_);
  }
  [[nodiscard]] bool running() const { return pid_ > 0; }
  void say(const std::string& line) { (void)!::write(stdin_, line.data(), line.size()); }
  // Appends whatever the process printed.
  void collect() {
    char buffer[4096];
    ssize_t n;
    while ((n = ::read(stdout_, buffer, sizeof(buffer))) > 0) output_.append(buffer, static_cast<std::size_t>(n));
  }
  [[nodiscard]] std::string last_line() const {
    const std::size_t end = output_.rfind('\n');
    if (end == std::string::npos) return {};
    const std::size_t begin = output_.rfind('\n', end - 1);
    return output_.substr(begin == std::string::npos ? 0 : begin + 1, end - (begin == std::string::npos ? 0 : begin + 1));
  }
  // "quit" on stdin ends the emulator; its exit status is returned.
  int quit() {
    say("quit\n");
    int status = -1;
    ::waitpid(pid_, &status, 0);
    pid_ = -1;
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  }

 private:
  pid_t pid_ = -1;
  int stdin_ = -1;
  int stdout_ = -1;
  std::string output_;
};

double field(const std::string& json, const std::string& key) {
  const std::size_t at = json.find("\"" + key + "\":");
  return at == std::string::npos ? std::nan("") : std::stod(json.substr(at + key.size() + 3));
}

TEST(DriveEmulatorProcess, DrivesAndGoesSilentOnRequest) {
  const std::string bus_name = "emu-" + std::to_string(::getpid());
  hal::can::VirtualCanBus bus;
  ASSERT_EQ(bus.open(bus_name, {}), hal::can::VirtualCanBus::OpenStatus::kOk);
  EmulatorProcess emulator({NBVSCOUT_DRIVE_EMULATOR, "--config", std::string(NBVSCOUT_SOURCE_DIR) + "/config/base.yaml",
                            "--backend", "virtual", "--interface", bus_name, "--pose-rate", "20", "--duration", "30"});
  ASSERT_TRUE(emulator.running());

  base::BaseController controller;
  ASSERT_EQ(controller.configure(base::BaseConfig{}), base::ConfigError::kOk);
  base::BaseLoop loop(bus, controller);
  std::int64_t now = monotonic_ns();
  controller.start(now);
  const auto run = [&](double seconds, auto each, auto done) {
    const std::int64_t end = monotonic_ns() + static_cast<std::int64_t>(seconds * 1e9);
    while (monotonic_ns() < end && !done()) {
      each();
      ::usleep(20'000);
      loop.tick(monotonic_ns());
    }
  };
  const auto never = [] { return false; };
  // Bring-up retries its NMT reset every second if the emulator was not listening yet.
  run(6.0, [] {}, [&] { return controller.status().state == base::BaseState::kReady; });
  ASSERT_EQ(controller.status().state, base::BaseState::kReady);
  run(1.5, [&] { (void)controller.command_velocity({0.2, 0.0}, monotonic_ns()); }, never);
  EXPECT_EQ(controller.status().state, base::BaseState::kMoving);
  emulator.collect();
  const std::string pose = emulator.last_line();
  ASSERT_FALSE(pose.empty());
  EXPECT_GT(field(pose, "x"), 0.1) << pose;
  EXPECT_NEAR(field(pose, "y"), 0.0, 1e-3) << pose;

  emulator.say("silent right\n");
  run(0.5, [&] { (void)controller.command_velocity({0.2, 0.0}, monotonic_ns()); }, never);
  EXPECT_EQ(controller.status().safety.heartbeat_losses, 1U);
  EXPECT_EQ(controller.status().state, base::BaseState::kHalted);
  EXPECT_EQ(emulator.quit(), 0);
}

}  // namespace
}  // namespace nbvscout::test
