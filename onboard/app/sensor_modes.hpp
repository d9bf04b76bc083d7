// SensorModes: what the robot's sensor is asked to deliver, over the Sick
// sensor server, as the link's commands set it (Gonzalez-Banos et al.
// 1999, section 5: speed modes of 1, 5 and 30 scans/s, batches on request,
// averaging by the sensor's electronics, continuous mode).
//
// The server has one mode at a time; this class adds what the link needs
// on top of it:
//   - a resume mode (continuous, rate:N or mean:N) and whether its scans
//     stream to the base at all (continuous on/off; a speed mode turns
//     streaming on);
//   - batches larger than the server's kMaxBatch, served as consecutive
//     chunks, after which the resume mode is restored;
//   - single scans on request (each stop of a 360-degree view), served as a
//     batch of one and then the resume mode restored. A view scan replaces a
//     batch in progress (the rest of the batch is dropped and counted).
//
// Memory: a few integers. Every call is O(1); nothing allocates or throws.
#pragma once

#include <cstdint>

#include "onboard/sensor_server/sick_config.hpp"
#include "onboard/sensor_server/sick_sensor_server.hpp"

namespace nbvscout::app {

class SensorModes {
 public:
  struct Counters {
    std::uint64_t refused = 0;         // a mode the server refused (kept the previous one)
    std::uint64_t batches_cut = 0;     // a batch abandoned for a view scan
  };

  explicit SensorModes(sensor_server::SickSensorServer& server) noexcept : server_(server) {}

  // The configured start mode (server.mode of sick.yaml).
  sensor_server::ServerStatus start(const sensor_server::StartMode& mode) noexcept;

  void set_rate(std::uint16_t scans_per_second) noexcept;
  void set_averaging(std::uint8_t scans) noexcept;  // 1 = off (continuous 0xB0 scans)
  void set_continuous(bool on) noexcept;
  void request_batch(std::uint16_t scans) noexcept;
  void request_single_scan() noexcept;

  // Whether the server's latest scans go to the base.
  [[nodiscard]] bool streaming() const noexcept { return streaming_ && remaining_ == 0 && !single_; }
  // A batch (or single scan) is being served.
  [[nodiscard]] bool collecting() const noexcept { return remaining_ > 0 || single_; }
  [[nodiscard]] bool single_pending() const noexcept { return single_; }
  // The server's completed batch has been sent: ask for the next chunk or resume.
  void batch_sent(std::size_t scans) noexcept;

  [[nodiscard]] const Counters& counters() const noexcept { return counters_; }

 private:
  void resume() noexcept;
  void chunk() noexcept;

  sensor_server::SickSensorServer& server_;
  sensor_server::Mode resume_mode_ = sensor_server::Mode::kContinuous;
  std::uint16_t resume_value_ = 0;
  bool streaming_ = true;
  std::uint32_t remaining_ = 0;  // scans of the link's batch still to serve
  bool single_ = false;
  Counters counters_{};
};

}  // namespace nbvscout::app
