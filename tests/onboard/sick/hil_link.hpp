// The hardware-in-the-loop rig of the sick_link tests: the real
// nbvscout-lms-emulator program on a real pseudo-terminal, the real driver
// over LibSerial (hal::serial::SerialPort) and the real sensor server, in
// one loop as the onboard program runs them. A CheckingSink sits between the
// driver and the server and compares every scan with the room the emulator
// ray casts, so a corrupt scan handed out cannot go unnoticed.
#pragma once

#include <unistd.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <memory>
#include <numbers>
#include <optional>
#include <string>
#include <vector>

#include "hal/serial/serial_port.hpp"
#include "onboard/sensor_server/link_wait.hpp"
#include "onboard/sensor_server/sick_sensor_server.hpp"
#include "onboard/sick/lms_driver.hpp"
#include "sim/lms_emulator/emulator_process.hpp"
#include "sim/lms_emulator/raycast_scan_source.hpp"
#include "sim/lms_emulator/rectangle_room.hpp"

namespace nbvscout::hil {

inline constexpr double kRoomW = 6.0;
inline constexpr double kRoomD = 4.0;
inline const core::Pose2 kPose{2.0, 1.5, 0.3};

// Counts scans that differ from the ray-cast room (mm units: 0.6 mm slack).
class CheckingSink final : public sick::ScanSink {
 public:
  explicit CheckingSink(sensor_server::SickSensorServer& server) : server_(server) {}

  void on_scan(const sick::LmsScan& s) noexcept override {
    ++scans;
    if (s.scan.count != expected_for_.size() || s.scan.angle_min != angle_min_ ||
        s.scan.angle_increment != increment_) {
      expected(s.scan.count, s.scan.angle_min, s.scan.angle_increment);
    }
    bool bad = false;
    for (std::size_t i = 0; i < s.scan.count; ++i) {
      const float e = expected_for_[i];
      const float g = s.scan.range[i];
      if (std::isfinite(e) != std::isfinite(g) || (std::isfinite(e) && std::abs(e - g) > 6e-4F)) bad = true;
    }
    if (bad) ++mismatches;
    last_stamp_ns = s.stamp_ns;
    last_header = s.header;
    server_.on_scan(s);
  }

  std::uint64_t scans = 0;
  std::uint64_t mismatches = 0;
  std::int64_t last_stamp_ns = 0;
  sick::MeasuredValuesHeader last_header{};

 private:
  // The room as the emulator casts it along the bearings the driver gave
  // the scan (so a subrange or a wrong angle shows as mismatches).
  void expected(std::size_t beams, float angle_min, float increment) noexcept {
    angle_min_ = angle_min;
    increment_ = increment;
    const lms_emulator::RectangleRoom room(kRoomW, kRoomD);
    lms_emulator::RaycastScanSource source(room, kPose, 50.0);
    expected_for_.assign(beams, 0.0F);
    // Back to the exact bearings in double: resolution in 1/100 deg and the
    // first beam's index from the right edge (-pi/2) of the 180 deg scan.
    const double cdeg = std::numbers::pi / 18000.0;
    const double inc = std::round(static_cast<double>(increment) / cdeg) * cdeg;
    const double first = std::round((static_cast<double>(angle_min) + std::numbers::pi / 2) / inc);
    (void)source.scan_at(0.0, {-std::numbers::pi / 2 + first * inc, inc, beams}, expected_for_);
    for (float& r : expected_for_) r = std::round(r * 1000.0F) / 1000.0F;
  }
  sensor_server::SickSensorServer& server_;
  std::vector<float> expected_for_;
  float angle_min_ = 0.0F;
  float increment_ = 0.0F;
};

class Link {
 public:
  // Starts the emulator (ray-cast room, plus `args`) and the driver.
  bool start(const std::vector<std::string>& args, std::uint16_t resolution_cdeg, std::string& error,
             std::uint16_t angle_deg = 180) {
    link_ = (std::filesystem::temp_directory_path() /
             ("nbv-lms-" + std::to_string(::getpid()) + "-" + std::to_string(++instances_)))
                .string();
    std::vector<std::string> all{"--room", "6x4", "--pose", "2,1.5,0.3"};
    all.insert(all.end(), args.begin(), args.end());
    if (!emulator.start(NBVSCOUT_LMS_EMULATOR, link_, all, error)) return false;
    server = std::make_unique<sensor_server::SickSensorServer>(sensor_server::ServerConfig{});
    sink = std::make_unique<CheckingSink>(*server);
    sick::DriverConfig config;
    config.device = link_;
    config.session.resolution_cdeg = resolution_cdeg;
    config.session.angle_deg = angle_deg;
    driver = std::make_unique<sick::LmsDriver>(port, config, *sink);
    driver->start();
    return true;
  }

  // One pass of the onboard loop.
  void step() {
    sensor_server::wait_for_link(port, 2);
    (void)driver->update();
    driver->request_output(forced_output ? *forced_output : server->wanted_output());
  }

  // Stops the driver and closes the port, as a process that exits does.
  void stop_driver() {
    driver.reset();
    port.close();
  }
  // A fresh driver (new session, nothing remembered) on the same device.
  void fresh_driver(std::uint16_t resolution_cdeg) {
    stop_driver();
    sick::DriverConfig config;
    config.device = link_;
    config.session.resolution_cdeg = resolution_cdeg;
    driver = std::make_unique<sick::LmsDriver>(port, config, *sink);
    driver->start();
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

  static double now_s() { return sick::LmsDriver::seconds(hal::serial::SerialPort::now_ns()); }

  lms_emulator::EmulatorProcess emulator;
  hal::serial::SerialPort port;
  std::unique_ptr<sensor_server::SickSensorServer> server;
  std::unique_ptr<CheckingSink> sink;
  std::unique_ptr<sick::LmsDriver> driver;
  std::optional<sick::OutputMode> forced_output;  // else what the sensor server asks for

 private:
  std::string link_;
  static inline int instances_ = 0;
};

// Reads an unsigned counter from the emulator's JSON line.
inline std::uint64_t json_counter(const std::string& json, const std::string& key) {
  const auto at = json.find("\"" + key + "\":");
  if (at == std::string::npos) return ~0ULL;
  return std::stoull(json.substr(at + key.size() + 3));
}

}  // namespace nbvscout::hil
