// Child: a program run by a test, with its stdin, and its stdout (and
// optionally stderr) captured; stop() signals it and reaps it. Test tooling.
#pragma once

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <optional>
#include <string>
#include <thread>
#include <vector>

extern char** environ;

namespace nbvscout::onboard_test {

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

}  // namespace nbvscout::onboard_test
