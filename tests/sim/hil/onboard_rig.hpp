// The onboard side of the nbvscout-sim HIL tests, as the onboard program
// runs it: the real LMS driver (onboard/sick over hal/serial's LibSerial
// port) on the simulator's pty link, and the real base controller (onboard/
// base, BaseLoop over hal/can's VirtualCanBus) on its bus, in one loop that
// waits on the port for at most 1 ms and ticks the controller at its loop
// rate. Every decoded scan is kept. Test tooling: allocates.
#pragma once

#include <time.h>

#include <chrono>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "hal/can/virtual_can_bus.hpp"
#include "hal/serial/serial_port.hpp"
#include "onboard/base/base_config_loader.hpp"
#include "onboard/base/base_loop.hpp"
#include "onboard/sensor_server/link_wait.hpp"
#include "onboard/sick/lms_driver.hpp"

namespace nbvscout::hil::test {

inline std::int64_t monotonic_ns() {
  timespec ts{};
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return static_cast<std::int64_t>(ts.tv_sec) * 1'000'000'000 + ts.tv_nsec;
}

inline double now_s() { return static_cast<double>(monotonic_ns()) * 1e-9; }

class KeepingSink final : public sick::ScanSink {
 public:
  void on_scan(const sick::LmsScan& s) noexcept override { scans.push_back(s); }
  std::vector<sick::LmsScan> scans;
};

class OnboardRig {
 public:
  // The base controller is configured from config/base.yaml with its
  // watchdogs widened (heartbeat, no-data, command timeout: a few hundred ms
  // instead of tens), because these tests are about motion, not deadlines,
  // and the simulator and this loop share two loaded cores with other
  // builds; tests/onboard/base checks the shipped timing.
  bool start_base(const std::string& bus_name, std::string& error) {
    base::LoadedBaseConfig loaded;
    error = base::load_base_config(std::string(NBVSCOUT_SOURCE_DIR) + "/config/base.yaml", loaded);
    if (!error.empty()) return false;
    config = loaded.base;
    config.heartbeat_period_s = 0.1;
    config.heartbeat_loss_periods = 3;
    config.master_heartbeat_timeout_s = 1.0;
    config.nodata_periods = 50;
    config.command_timeout_s = 1.0;
    if (bus.open(bus_name, {}) != hal::can::VirtualCanBus::OpenStatus::kOk) {
      error = "cannot open virtual bus " + bus_name;
      return false;
    }
    if (controller.configure(config) != base::ConfigError::kOk) {
      error = "base config invalid";
      return false;
    }
    loop = std::make_unique<base::BaseLoop>(bus, controller);
    next_tick_ = monotonic_ns();
    controller.start(next_tick_);
    return true;
  }

  void start_lms(const std::string& device) {
    sick::DriverConfig c;
    c.device = device;
    c.session.resolution_cdeg = 50;
    driver = std::make_unique<sick::LmsDriver>(port, c, sink);
    driver->start();
  }

  // One pass of the loop.
  void step() {
    if (driver) {
      sensor_server::wait_for_link(port, 1);
      (void)driver->update();
    } else {
      const timespec ts{0, 1'000'000};
      ::nanosleep(&ts, nullptr);
    }
    if (loop && monotonic_ns() >= next_tick_) {
      if (each_tick) each_tick();
      loop->tick(monotonic_ns());
      next_tick_ += controller.period_ns();
      if (next_tick_ < monotonic_ns()) next_tick_ = monotonic_ns();
    }
  }

  // The controller's state and counters, for failure messages.
  [[nodiscard]] std::string describe() const {
    const base::BaseStatus& s = controller.status();
    return "state " + std::to_string(static_cast<int>(s.state)) + ", halt reason " +
           std::to_string(static_cast<int>(s.halt_reason)) + ", heartbeat losses " +
           std::to_string(s.safety.heartbeat_losses) + ", drive faults " + std::to_string(s.safety.drive_faults) +
           ", no-data " + std::to_string(s.safety.nodata_events) + ", command timeouts " +
           std::to_string(s.safety.command_timeouts) + ", tx dropped " + std::to_string(s.protocol.tx_dropped) +
           ", bus rx dropped " + std::to_string(bus.counters().rx_dropped);
  }

  template <typename Done>
  bool run_until(Done done, double timeout_s) {
    const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
    while (std::chrono::steady_clock::now() < end) {
      step();
      if (done()) return true;
    }
    return false;
  }
  void run_for(double seconds) {
    (void)run_until([] { return false; }, seconds);
  }

  base::BaseConfig config{};
  hal::can::VirtualCanBus bus;
  base::BaseController controller;
  std::unique_ptr<base::BaseLoop> loop;
  std::function<void()> each_tick;
  hal::serial::SerialPort port;
  KeepingSink sink;
  std::unique_ptr<sick::LmsDriver> driver;

 private:
  std::int64_t next_tick_ = 0;
};

}  // namespace nbvscout::hil::test
