// A program under test run as a user runs it: fork + exec with its stdout
// and stderr in one file, an optional address-space limit (RLIMIT_AS, or
// AddressSanitizer's max_allocation_size_mb in a sanitizer build, so an
// input that makes it allocate gigabytes fails fast instead of exhausting
// the machine), and a deadline after which it is killed. start() returns at
// once; wait() collects the exit status (or the signal that ended it).
//
// Test-side code: one fork per run, the output read once at the end.
#pragma once

#include <fcntl.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <string>
#include <thread>
#include <vector>

namespace nbvscout::test {

struct ProgramRun {
  pid_t pid = -1;
  std::string output_path;
  int exit_status = -1;  // when it exited
  int signal = 0;        // when a signal ended it
  std::string output;    // stdout and stderr, interleaved

  // Spawns argv[0] with the rest as its arguments.
  [[nodiscard]] bool start(const std::vector<std::string>& argv, const std::string& output_file,
                           std::uint64_t address_space_bytes = 0) {
    output_path = output_file;
    std::vector<char*> args;
    for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
    args.push_back(nullptr);
    pid = ::fork();
    if (pid < 0) return false;
    if (pid == 0) {
      const int fd = ::open(output_file.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0600);
      const int null_in = ::open("/dev/null", O_RDONLY);
      if (fd < 0 || null_in < 0) ::_exit(126);
      ::dup2(null_in, STDIN_FILENO);
      ::dup2(fd, STDOUT_FILENO);
      ::dup2(fd, STDERR_FILENO);
      if (address_space_bytes > 0) {
#if defined(__SANITIZE_ADDRESS__)
        // AddressSanitizer reserves terabytes of shadow address space, so
        // under it an RLIMIT_AS stops the program before main. Its own
        // allocator enforces the same bound instead: a larger allocation
        // fails (std::bad_alloc), as it would at the address-space limit.
        char options[96];
        std::snprintf(options, sizeof options, "max_allocation_size_mb=%llu:allocator_may_return_null=1",
                      static_cast<unsigned long long>(address_space_bytes >> 20));
        ::setenv("ASAN_OPTIONS", options, 1);
#else
        const rlimit limit{address_space_bytes, address_space_bytes};
        ::setrlimit(RLIMIT_AS, &limit);
#endif
      }
      ::execv(args[0], args.data());
      ::_exit(127);
    }
    return true;
  }

  // Waits for the exit (killing it after timeout_s). True if it ended by itself.
  bool wait(double timeout_s = 60.0) {
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
    int status = 0;
    bool ended = false;
    while (true) {
      const pid_t r = ::waitpid(pid, &status, WNOHANG);
      if (r == pid) {
        ended = true;
        break;
      }
      if (r < 0) return false;
      if (std::chrono::steady_clock::now() > deadline) {
        ::kill(pid, SIGKILL);
        ::waitpid(pid, &status, 0);
        break;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    pid = -1;
    if (WIFEXITED(status)) exit_status = WEXITSTATUS(status);
    if (WIFSIGNALED(status)) signal = WTERMSIG(status);
    std::ifstream in(output_path);
    output.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
    return ended;
  }

  // What a failure message needs.
  [[nodiscard]] std::string describe() const {
    return "exit status " + std::to_string(exit_status) + ", signal " + std::to_string(signal) + ", output:\n" +
           output;
  }
};

// start() + wait().
inline ProgramRun run_program(const std::vector<std::string>& argv, const std::string& output_file,
                              std::uint64_t address_space_bytes = 0, double timeout_s = 60.0) {
  ProgramRun run;
  if (run.start(argv, output_file, address_space_bytes)) static_cast<void>(run.wait(timeout_s));
  return run;
}

}  // namespace nbvscout::test
