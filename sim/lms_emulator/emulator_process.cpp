#include "sim/lms_emulator/emulator_process.hpp"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <spawn.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <thread>

extern char** environ;

namespace nbvscout::lms_emulator {

EmulatorProcess::~EmulatorProcess() { (void)stop(); }

std::string EmulatorProcess::read_line(int timeout_ms) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::milliseconds(timeout_ms);
  while (true) {
    const auto nl = pending_.find('\n');
    if (nl != std::string::npos) {
      std::string line = pending_.substr(0, nl);
      pending_.erase(0, nl + 1);
      return line;
    }
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - std::chrono::steady_clock::now());
    if (left.count() <= 0 || out_fd_ < 0) return {};
    pollfd p{out_fd_, POLLIN, 0};
    if (::poll(&p, 1, static_cast<int>(left.count())) <= 0) continue;
    char buf[512];
    const ssize_t n = ::read(out_fd_, buf, sizeof buf);
    if (n <= 0) {
      std::string rest;
      rest.swap(pending_);
      return rest;
    }
    pending_.append(buf, static_cast<std::size_t>(n));
  }
}

bool EmulatorProcess::start(const std::string& program, const std::string& link,
                            const std::vector<std::string>& args, std::string& error) {
  int pipe_fds[2];
  if (::pipe(pipe_fds) != 0) {
    error = "pipe failed";
    return false;
  }
  link_ = link;
  std::vector<std::string> all{program, "--link", link};
  all.insert(all.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (auto& a : all) argv.push_back(a.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, pipe_fds[1], STDOUT_FILENO);
  posix_spawn_file_actions_addclose(&actions, pipe_fds[0]);
  const int rc = ::posix_spawn(&pid_, program.c_str(), &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  ::close(pipe_fds[1]);
  out_fd_ = pipe_fds[0];
  if (rc != 0) {
    error = "cannot start " + program;
    pid_ = -1;
    return false;
  }
  slave_path_ = read_line(5000);
  if (slave_path_.empty()) {
    error = program + " printed no slave path";
    return false;
  }
  struct stat st{};
  for (int i = 0; i < 100 && ::stat(link.c_str(), &st) != 0; ++i) std::this_thread::sleep_for(std::chrono::milliseconds(10));
  return true;
}

bool EmulatorProcess::unplug() const { return pid_ > 0 && ::kill(pid_, SIGUSR1) == 0; }

std::string EmulatorProcess::stop() {
  if (pid_ <= 0) return {};
  ::kill(pid_, SIGTERM);
  std::string last;
  for (std::string line = read_line(3000); !line.empty(); line = read_line(3000)) last = line;
  int status = 0;
  ::waitpid(pid_, &status, 0);
  pid_ = -1;
  if (out_fd_ >= 0) ::close(out_fd_);
  out_fd_ = -1;
  return last;
}

}  // namespace nbvscout::lms_emulator
