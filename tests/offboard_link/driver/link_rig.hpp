// LinkRig: a robot link client and a base link server on real loopback TCP,
// optionally through a TcpProxy (the "radio"), stepped in one thread with a
// simulated clock: each step services every socket once and advances the
// clock by `dt`, so a 10 s radio drop takes a fraction of a second.
#pragma once

#include <gtest/gtest.h>

#include <chrono>
#include <functional>
#include <memory>
#include <optional>

#include "offboard_link/driver/link_client_driver.hpp"
#include "offboard_link/driver/link_server_driver.hpp"
#include "offboard_link/link_client.hpp"
#include "offboard_link/link_server.hpp"
#include "tests/offboard_link/link_test_support.hpp"
#include "tests/offboard_link/driver/tcp_proxy.hpp"

namespace nbvscout::link::test {

struct RigOptions {
  bool via_proxy = true;
  std::size_t ring_records = 1024;
  std::size_t ring_bytes = 1U << 20U;
  LinkKey robot_key = key_of(1);
  LinkKey base_key = key_of(1);
  std::uint64_t robot_boot_id = 0xB007;
  LinkClientConfig client{};
};

class LinkRig {
 public:
  using Storage = ResendRingStorage<4096, (4U << 20U)>;

  explicit LinkRig(const RigOptions& o = {})
      : options_(o),
        server_(o.base_key, LinkServerConfig{o.client.handshake_timeout, o.client.rx_timeout}, 0xBA5E),
        server_driver_(server_),
        storage_(std::make_unique<Storage>()),
        ring_(std::span<RingRecord>(storage_->records).first(o.ring_records),
              std::span<std::uint8_t>(storage_->bytes).first(o.ring_bytes)),
        client_(std::make_unique<LinkClient>(o.robot_key, ring_, o.robot_boot_id)) {
    const std::optional<hal::net::SocketAddress> any = hal::net::SocketAddress::parse("127.0.0.1", 0);
    EXPECT_EQ(server_driver_.listen(*any), hal::net::NetStatus::kOk);
    std::uint16_t port = server_driver_.port();
    if (o.via_proxy) {
      proxy_ = std::make_unique<TcpProxy>(*hal::net::SocketAddress::parse("127.0.0.1", server_driver_.port()));
      port = proxy_->port();
    }
    EXPECT_EQ(client_->configure(o.client), ClientConfigError::kOk);
    client_driver_ = std::make_unique<link::LinkClientDriver>(*hal::net::SocketAddress::parse("127.0.0.1", port), *client_);
  }

  void step(std::chrono::milliseconds dt = std::chrono::milliseconds(10)) {
    if (proxy_) proxy_->step();
    client_driver_->service(now_);
    if (proxy_) proxy_->step();
    server_driver_.run_once(std::chrono::milliseconds(0), now_);
    if (proxy_) proxy_->step();
    client_driver_->service(now_);
    now_ += dt;
  }

  // Steps until `done` holds; false after `max_steps`.
  bool run_until(const std::function<bool()>& done, int max_steps = 3000) {
    for (int i = 0; i < max_steps; ++i) {
      if (done()) return true;
      step();
    }
    return done();
  }

  bool connect() {
    return run_until([&] { return client_->state() == LinkClient::State::kConnected && server_.robot_connected(); });
  }

  [[nodiscard]] TimePoint now() const { return now_; }
  LinkClient& client() { return *client_; }
  LinkServer& server() { return server_; }
  link::LinkServerDriver& server_driver() { return server_driver_; }
  link::LinkClientDriver& client_driver() { return *client_driver_; }
  TcpProxy& proxy() { return *proxy_; }
  ResendRing& ring() { return ring_; }

 private:
  RigOptions options_;
  TimePoint now_ = TimePoint{} + std::chrono::hours(1);
  LinkServer server_;
  link::LinkServerDriver server_driver_;
  std::unique_ptr<TcpProxy> proxy_;
  std::unique_ptr<Storage> storage_;
  ResendRing ring_;
  std::unique_ptr<LinkClient> client_;
  std::unique_ptr<link::LinkClientDriver> client_driver_;
};

}  // namespace nbvscout::link::test
