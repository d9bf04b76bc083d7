// SimProcess: runs nbvscout-sim as a child process for hardware-in-the-loop
// and end-to-end tests, so the onboard code under test talks to a separate
// process over the real pty and the real bus.
//
// start() spawns it (stdin and stdout on pipes, stderr inherited) and waits
// for its "started" line; a reader thread parses every stdout line as JSON
// (the simulator's one-object-per-line protocol) and keeps them, so the
// child never blocks on a full pipe. say() writes a stdin command; the
// latest or all lines of a type can be read, or waited for. stop() signals
// the process and returns its exit status. Allocates freely (test tooling);
// every accessor is O(lines kept).
#pragma once

#include <sys/types.h>

#include <condition_variable>
#include <functional>
#include <mutex>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <thread>
#include <vector>

namespace nbvscout::hil {

class SimProcess {
 public:
  SimProcess() = default;
  ~SimProcess();
  SimProcess(const SimProcess&) = delete;
  SimProcess& operator=(const SimProcess&) = delete;

  // False with `error` set if it does not start or prints no "started" line
  // within timeout_s (its exit status is then in error).
  [[nodiscard]] bool start(const std::string& program, const std::vector<std::string>& args, double timeout_s,
                           std::string& error);
  [[nodiscard]] const nlohmann::json& started() const { return started_; }
  // Writes one command line (the newline is added).
  [[nodiscard]] bool say(const std::string& command) const;

  [[nodiscard]] std::optional<nlohmann::json> latest(const std::string& type) const;
  [[nodiscard]] std::vector<nlohmann::json> all(const std::string& type) const;
  // Waits for a line of `type`, printed after this call, for which `accept`
  // is true (or any, without it).
  [[nodiscard]] std::optional<nlohmann::json> wait_for(const std::string& type, double timeout_s,
                                                       const std::function<bool(const nlohmann::json&)>& accept = {});

  // Sends `signal` and waits up to timeout_s for the exit; its status
  // (-1 if it had to be killed or was not running).
  int stop(int signal, double timeout_s);
  // Waits for an exit without signalling (after "quit"); -1 on time-out.
  int wait(double timeout_s);
  [[nodiscard]] pid_t pid() const { return pid_; }

 private:
  void read_lines();
  void finish();

  pid_t pid_ = -1;
  int stdin_fd_ = -1;
  int stdout_fd_ = -1;
  std::thread reader_;
  mutable std::mutex mutex_;
  std::condition_variable changed_;
  std::vector<nlohmann::json> lines_;
  bool closed_ = false;
  nlohmann::json started_;
};

}  // namespace nbvscout::hil
