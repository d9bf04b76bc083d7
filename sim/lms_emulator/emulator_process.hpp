// EmulatorProcess: runs the nbvscout-lms-emulator program as a child process
// for hardware-in-the-loop tests and benchmarks, so that the driver under
// test talks to a separate process over a real pseudo-terminal.
//
// start() spawns it with the given arguments (plus --link PATH), reads the
// slave path it prints, and waits for the link to appear. unplug() sends
// SIGUSR1; stop() sends SIGTERM and returns the counters it prints as JSON
// text. Allocates freely (test tooling).
#pragma once

#include <sys/types.h>

#include <string>
#include <vector>

namespace nbvscout::lms_emulator {

class EmulatorProcess {
 public:
  EmulatorProcess() = default;
  ~EmulatorProcess();
  EmulatorProcess(const EmulatorProcess&) = delete;
  EmulatorProcess& operator=(const EmulatorProcess&) = delete;

  // False with `error` set if the program does not start or print its path.
  [[nodiscard]] bool start(const std::string& program, const std::string& link,
                           const std::vector<std::string>& args, std::string& error);
  [[nodiscard]] bool unplug() const;
  // Stops the emulator; returns its last stdout line (the counters JSON).
  std::string stop();

  [[nodiscard]] const std::string& slave_path() const { return slave_path_; }
  [[nodiscard]] pid_t pid() const { return pid_; }

 private:
  std::string read_line(int timeout_ms);

  pid_t pid_ = -1;
  int out_fd_ = -1;
  std::string pending_;
  std::string slave_path_;
  std::string link_;
};

}  // namespace nbvscout::lms_emulator
