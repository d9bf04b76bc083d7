#include "sim/hil/sim_process.hpp"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>

extern char** environ;

namespace nbvscout::hil {

namespace {

using Clock = std::chrono::steady_clock;

Clock::time_point after(double seconds) {
  return Clock::now() + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(seconds));
}

}  // namespace

SimProcess::~SimProcess() {
  if (pid_ > 0) (void)stop(SIGTERM, 5.0);
  finish();
}

bool SimProcess::start(const std::string& program, const std::vector<std::string>& args, double timeout_s,
                       std::string& error) {
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    lines_.clear();
    closed_ = false;
    started_ = nlohmann::json();
  }
  int in[2];
  int out[2];
  if (::pipe2(in, O_CLOEXEC) != 0) {
    error = "pipe failed";
    return false;
  }
  if (::pipe2(out, O_CLOEXEC) != 0) {
    ::close(in[0]);
    ::close(in[1]);
    error = "pipe failed";
    return false;
  }
  std::vector<std::string> all{program};
  all.insert(all.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (std::string& a : all) argv.push_back(a.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, in[0], STDIN_FILENO);
  posix_spawn_file_actions_adddup2(&actions, out[1], STDOUT_FILENO);
  const int rc = ::posix_spawn(&pid_, program.c_str(), &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  ::close(in[0]);
  ::close(out[1]);
  stdin_fd_ = in[1];
  stdout_fd_ = out[0];
  if (rc != 0) {
    pid_ = -1;
    error = "cannot start " + program;
    return false;
  }
  reader_ = std::thread([this] { read_lines(); });
  std::unique_lock<std::mutex> lock(mutex_);
  const auto deadline = after(timeout_s);
  const auto has_started = [&] {
    for (const auto& j : lines_) {
      if (j.is_object() && j.value("type", "") == "started") return true;
    }
    return closed_;
  };
  if (!changed_.wait_until(lock, deadline, has_started) || closed_) {
    lock.unlock();
    const int status = stop(SIGTERM, 2.0);
    error = program + " printed no started line (exit status " + std::to_string(status) + ")";
    return false;
  }
  for (const auto& j : lines_) {
    if (j.value("type", "") == "started") started_ = j;
  }
  return true;
}

void SimProcess::read_lines() {
  std::string pending;
  char buffer[4096];
  for (;;) {
    const ssize_t n = ::read(stdout_fd_, buffer, sizeof buffer);
    if (n <= 0) break;
    pending.append(buffer, static_cast<std::size_t>(n));
    std::size_t eol;
    while ((eol = pending.find('\n')) != std::string::npos) {
      nlohmann::json j = nlohmann::json::parse(pending.substr(0, eol), nullptr, false);
      pending.erase(0, eol + 1);
      if (j.is_discarded() || !j.is_object()) continue;
      const std::lock_guard<std::mutex> lock(mutex_);
      lines_.push_back(std::move(j));
      changed_.notify_all();
    }
  }
  const std::lock_guard<std::mutex> lock(mutex_);
  closed_ = true;
  changed_.notify_all();
}

bool SimProcess::say(const std::string& command) const {
  if (stdin_fd_ < 0) return false;
  const std::string line = command + "\n";
  return ::write(stdin_fd_, line.data(), line.size()) == static_cast<ssize_t>(line.size());
}

std::optional<nlohmann::json> SimProcess::latest(const std::string& type) const {
  const std::lock_guard<std::mutex> lock(mutex_);
  for (auto it = lines_.rbegin(); it != lines_.rend(); ++it) {
    if (it->value("type", "") == type) return *it;
  }
  return std::nullopt;
}

std::vector<nlohmann::json> SimProcess::all(const std::string& type) const {
  const std::lock_guard<std::mutex> lock(mutex_);
  std::vector<nlohmann::json> out;
  for (const auto& j : lines_) {
    if (j.value("type", "") == type) out.push_back(j);
  }
  return out;
}

std::optional<nlohmann::json> SimProcess::wait_for(const std::string& type, double timeout_s,
                                                   const std::function<bool(const nlohmann::json&)>& accept) {
  std::unique_lock<std::mutex> lock(mutex_);
  std::size_t seen = lines_.size();
  const auto deadline = after(timeout_s);
  for (;;) {
    for (; seen < lines_.size(); ++seen) {
      const nlohmann::json& j = lines_[seen];
      if (j.value("type", "") == type && (!accept || accept(j))) return j;
    }
    if (closed_ || changed_.wait_until(lock, deadline) == std::cv_status::timeout) {
      for (; seen < lines_.size(); ++seen) {
        const nlohmann::json& j = lines_[seen];
        if (j.value("type", "") == type && (!accept || accept(j))) return j;
      }
      return std::nullopt;
    }
  }
}

int SimProcess::wait(double timeout_s) {
  if (pid_ <= 0) return -1;
  const auto deadline = after(timeout_s);
  int status = 0;
  while (Clock::now() < deadline) {
    const pid_t r = ::waitpid(pid_, &status, WNOHANG);
    if (r == pid_) {
      pid_ = -1;
      finish();
      return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    }
    ::usleep(5000);
  }
  return -1;
}

int SimProcess::stop(int signal, double timeout_s) {
  if (pid_ <= 0) return -1;
  ::kill(pid_, signal);
  const int status = wait(timeout_s);
  if (pid_ > 0) {
    ::kill(pid_, SIGKILL);
    ::waitpid(pid_, nullptr, 0);
    pid_ = -1;
    finish();
  }
  return status;
}

void SimProcess::finish() {
  if (stdin_fd_ >= 0) ::close(stdin_fd_);
  stdin_fd_ = -1;
  if (reader_.joinable()) reader_.join();
  if (stdout_fd_ >= 0) ::close(stdout_fd_);
  stdout_fd_ = -1;
}

}  // namespace nbvscout::hil
