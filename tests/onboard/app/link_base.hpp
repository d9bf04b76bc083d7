// LinkBase: the base's end of the radio link (link::LinkServer over real
// loopback TCP) on its own thread, keeping what the robot sent (models,
// the last status, acks, raw scans) and sending the commands queued by the
// test. Test tooling: allocates freely on its thread.
#pragma once

#include <atomic>
#include <chrono>
#include <deque>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "hal/net/socket_address.hpp"
#include "offboard_link/driver/link_server_driver.hpp"
#include "offboard_link/link_server.hpp"


namespace nbvscout::onboard_test {

inline const std::string kKeyHex = "00112233445566778899aabbccddeeff00112233445566778899aabbccddeeff";

class LinkBase {
 public:
  struct Model {
    std::uint32_t seq = 0;
    double stamp_s = 0.0;
    core::Pose2 pose;
    std::uint16_t polylines = 0;
    std::uint16_t vertices = 0;
    double fov_rad = 0.0;
    double max_range_m = 0.0;
    std::uint8_t view_stop = 0;
  };

  LinkBase() : key_(parse_key()), server_(key_, link::LinkServerConfig{}, 0xBA5E), driver_(server_) {}
  ~LinkBase() { stop(); }

  bool start() {
    if (driver_.listen(*hal::net::SocketAddress::parse("127.0.0.1", 0)) != hal::net::NetStatus::kOk) return false;
    thread_ = std::thread([this] { run(); });
    return true;
  }
  void stop() {
    running_ = false;
    if (thread_.joinable()) thread_.join();
  }
  [[nodiscard]] std::uint16_t port() const { return driver_.port(); }

  // Cuts every connection with a TCP reset, as a crashing base would.
  void abort_connections() { abort_ = true; }

  bool send(link::Command c) {
    std::lock_guard<std::mutex> lock(mutex_);
    outbox_.push_back(c);
    return true;
  }
  [[nodiscard]] bool connected() const { return connected_.load(); }
  std::vector<Model> models() {
    std::lock_guard<std::mutex> lock(mutex_);
    return models_;
  }
  std::size_t model_count() {
    std::lock_guard<std::mutex> lock(mutex_);
    return models_.size();
  }
  std::optional<link::Status> last_status() {
    std::lock_guard<std::mutex> lock(mutex_);
    return status_;
  }
  std::vector<link::Ack> acks() {
    std::lock_guard<std::mutex> lock(mutex_);
    return acks_;
  }
  std::size_t raw_scans() {
    std::lock_guard<std::mutex> lock(mutex_);
    return raw_scans_;
  }
  link::LinkServer::Counters counters() {
    std::lock_guard<std::mutex> lock(mutex_);
    return counters_;
  }

 private:
  static link::LinkKey parse_key() {
    link::LinkKey k;
    (void)k.parse_hex(kKeyHex);
    return k;
  }
  void run() {
    while (running_) {
      driver_.run_once(std::chrono::milliseconds(5), link::LinkClock::now());
      if (abort_.exchange(false)) driver_.abort_all();
      std::lock_guard<std::mutex> lock(mutex_);
      connected_ = server_.robot_connected();
      while (!outbox_.empty() && server_.robot_connected()) {
        link::Command c = outbox_.front();
        if (!server_.send_command(c)) break;
        outbox_.pop_front();
      }
      while (auto m = server_.pop_model()) {
        models_.push_back(Model{m->model_seq, m->stamp_s, m->odometry, m->polyline_count, m->vertex_count,
                                m->sensor.fov_rad, m->sensor.max_range_m, m->view_stop});
      }
      while (auto s = server_.pop_status()) status_ = *s;
      while (auto a = server_.pop_command_ack()) acks_.push_back(*a);
      while (auto r = server_.pop_raw_scan()) ++raw_scans_;
      counters_ = server_.counters();
    }
  }

  link::LinkKey key_;
  link::LinkServer server_;
  link::LinkServerDriver driver_;
  std::thread thread_;
  std::atomic<bool> running_{true};
  std::atomic<bool> connected_{false};
  std::atomic<bool> abort_{false};
  std::mutex mutex_;
  std::deque<link::Command> outbox_;
  std::vector<Model> models_;
  std::optional<link::Status> status_;
  std::vector<link::Ack> acks_;
  std::size_t raw_scans_ = 0;
  link::LinkServer::Counters counters_{};
};

}  // namespace nbvscout::onboard_test
