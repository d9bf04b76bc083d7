#include "tests/browser/chromedriver_process.hpp"

#include <arpa/inet.h>
#include <fcntl.h>
#include <httplib.h>
#include <netinet/in.h>
#include <signal.h>
#include <spawn.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstring>
#include <nlohmann/json.hpp>
#include <thread>
#include <vector>

extern char** environ;

namespace nbvscout::browser_test {

namespace {

// A loopback port nobody listens on now (the kernel's choice for port 0).
std::uint16_t free_port() {
  const int s = ::socket(AF_INET, SOCK_STREAM, 0);
  if (s < 0) return 0;
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  a.sin_port = 0;
  socklen_t len = sizeof(a);
  std::uint16_t port = 0;
  if (::bind(s, reinterpret_cast<sockaddr*>(&a), sizeof(a)) == 0 &&
      ::getsockname(s, reinterpret_cast<sockaddr*>(&a), &len) == 0) {
    port = ntohs(a.sin_port);
  }
  ::close(s);
  return port;
}

}  // namespace

bool ChromeDriverProcess::start(const std::filesystem::path& log, std::chrono::milliseconds timeout,
                                std::string& error) {
  if (pid_ > 0) {
    error = "chromedriver is already running";
    return false;
  }
  port_ = free_port();
  if (port_ == 0) {
    error = "no free loopback port";
    return false;
  }
  std::vector<std::string> args = {binary_.string(), "--port=" + std::to_string(port_), "--allowed-ips=127.0.0.1"};
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);

  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, log.c_str(), O_WRONLY | O_CREAT | O_APPEND, 0644);
  posix_spawn_file_actions_adddup2(&actions, STDOUT_FILENO, STDERR_FILENO);
  posix_spawn_file_actions_addopen(&actions, STDIN_FILENO, "/dev/null", O_RDONLY, 0);
  posix_spawnattr_t attr;
  posix_spawnattr_init(&attr);
  posix_spawnattr_setflags(&attr, POSIX_SPAWN_SETPGROUP);
  posix_spawnattr_setpgroup(&attr, 0);  // its own group, id = its pid
  pid_t pid = -1;
  const int rc = ::posix_spawn(&pid, binary_.c_str(), &actions, &attr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  posix_spawnattr_destroy(&attr);
  if (rc != 0) {
    error = "cannot start " + binary_.string() + ": " + std::strerror(rc);
    return false;
  }
  pid_ = pid;

  httplib::Client client("127.0.0.1", port_);
  client.set_connection_timeout(0, 200000);
  client.set_read_timeout(1, 0);
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  while (std::chrono::steady_clock::now() < deadline) {
    int status = 0;
    if (::waitpid(pid_, &status, WNOHANG) == pid_) {
      pid_ = -1;
      error = "chromedriver exited at start (see " + log.string() + ")";
      return false;
    }
    if (const auto r = client.Get("/status"); r && r->status == 200) {
      const auto j = nlohmann::json::parse(r->body, nullptr, false);
      if (!j.is_discarded() && j.contains("value") && j["value"].value("ready", false)) return true;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  error = "chromedriver did not become ready within " + std::to_string(timeout.count()) + " ms";
  stop();
  return false;
}

void ChromeDriverProcess::stop() {
  if (pid_ <= 0) return;
  ::kill(-pid_, SIGTERM);
  // Wait for the driver to exit without reaping it: while it is a zombie its
  // id still names its group, so the group kill below cannot hit a stranger.
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(5);
  siginfo_t info{};
  while (true) {
    info.si_pid = 0;
    if (::waitid(P_PID, static_cast<id_t>(pid_), &info, WEXITED | WNOHANG | WNOWAIT) != 0 || info.si_pid == pid_) break;
    if (std::chrono::steady_clock::now() > deadline) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  // Chromium's processes may outlive the driver in its group: end them too.
  ::kill(-pid_, SIGKILL);
  int status = 0;
  (void)::waitpid(pid_, &status, 0);
  pid_ = -1;
}

}  // namespace nbvscout::browser_test
