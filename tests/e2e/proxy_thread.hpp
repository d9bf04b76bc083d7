// ProxyThread: the radio of the e2e test, a TcpProxy (tests/link) between
// nbvscout-onboard and nbvscout-nbv, stepped in a thread of the test
// process every millisecond. The thread alone touches the proxy; the test
// only sets the mode (an atomic the thread hands to the proxy before each
// step), so black-holing the link for a while is a store, not a race.
//
// Test tooling. Memory: the proxy's buffers. Complexity: O(bytes) per step.
#pragma once

#include <atomic>
#include <cstdint>
#include <memory>
#include <thread>

#include "tests/offboard_link/driver/tcp_proxy.hpp"

namespace nbvscout::e2e_test {

class ProxyThread {
 public:
  using Mode = link::test::TcpProxy::Mode;

  explicit ProxyThread(std::uint16_t upstream_port)
      : proxy_(*hal::net::SocketAddress::parse("127.0.0.1", upstream_port)), port_(proxy_.port()) {
    thread_ = std::thread([this] {
      while (!quit_.load()) {
        proxy_.set_mode(mode_.load());
        proxy_.step();
        std::this_thread::sleep_for(std::chrono::milliseconds(1));
      }
      proxy_.reset_all();
    });
  }
  ~ProxyThread() {
    quit_.store(true);
    thread_.join();
  }
  ProxyThread(const ProxyThread&) = delete;
  ProxyThread& operator=(const ProxyThread&) = delete;

  [[nodiscard]] std::uint16_t port() const { return port_; }
  void set_mode(Mode m) { mode_.store(m); }

 private:
  link::test::TcpProxy proxy_;
  std::uint16_t port_;
  std::atomic<Mode> mode_{Mode::kForward};
  std::atomic<bool> quit_{false};
  std::thread thread_;
};

}  // namespace nbvscout::e2e_test
