// DrivesThread: the two wheel drives (drive_emulator::DriveEmulator) on a virtual CAN
// bus, pumped at about 1 kHz on a thread of the test, so the test can read
// their ground truth. Test tooling.
#pragma once

#include <poll.h>

#include <atomic>
#include <memory>
#include <mutex>
#include <string>
#include <thread>

#include "hal/can/virtual_can_bus.hpp"
#include "hal/os/monotonic_clock.hpp"
#include "onboard/base/base_config.hpp"
#include "sim/drive_emulator/emulator_node.hpp"

namespace nbvscout::onboard_test {

class DrivesThread {
 public:
  ~DrivesThread() { stop(); }
  bool start(const std::string& bus_name, const base::BaseConfig& config) {
    if (bus_.open(bus_name, {}) != hal::can::VirtualCanBus::OpenStatus::kOk) return false;
    drive_emulator::DriveEmulatorOptions o;
    o.base = config;
    emulator_ = std::make_unique<drive_emulator::DriveEmulator>(o);
    node_ = std::make_unique<drive_emulator::EmulatorNode>(bus_, *emulator_);
    node_->power_on(hal::os::now_ns());
    thread_ = std::thread([this] {
      while (running_) {
        pollfd p{bus_.poll_fd(), POLLIN, 0};
        (void)::poll(&p, 1, 1);
        std::lock_guard<std::mutex> lock(mutex_);
        node_->pump(hal::os::now_ns());
        truth_ = emulator_->ground_truth();
        twist_ = emulator_->ground_truth_twist();
      }
    });
    return true;
  }
  void stop() {
    running_ = false;
    if (thread_.joinable()) thread_.join();
  }
  core::Pose2 truth() {
    std::lock_guard<std::mutex> lock(mutex_);
    return truth_;
  }
  base::Twist2D twist() {
    std::lock_guard<std::mutex> lock(mutex_);
    return twist_;
  }
  std::uint64_t frames_received() {
    std::lock_guard<std::mutex> lock(mutex_);
    return node_->rx_frames();
  }

 private:
  hal::can::VirtualCanBus bus_;
  std::unique_ptr<drive_emulator::DriveEmulator> emulator_;
  std::unique_ptr<drive_emulator::EmulatorNode> node_;
  std::thread thread_;
  std::atomic<bool> running_{true};
  std::mutex mutex_;
  core::Pose2 truth_{};
  base::Twist2D twist_{};
};

}  // namespace nbvscout::onboard_test
