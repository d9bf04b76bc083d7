#include "onboard/app/sensor_modes.hpp"

#include <algorithm>

namespace nbvscout::app {

using sensor_server::Mode;
using sensor_server::ServerStatus;
using sensor_server::SickSensorServer;

ServerStatus SensorModes::start(const sensor_server::StartMode& mode) noexcept {
  const ServerStatus s = sensor_server::apply(mode, server_);
  if (s != ServerStatus::kOk) return s;
  if (mode.mode == Mode::kBatch) {
    resume_mode_ = Mode::kContinuous;
    resume_value_ = 0;
    remaining_ = mode.value;
  } else {
    resume_mode_ = mode.mode;
    resume_value_ = mode.value;
  }
  streaming_ = true;
  return ServerStatus::kOk;
}

void SensorModes::resume() noexcept {
  const ServerStatus s = sensor_server::apply({resume_mode_, resume_value_}, server_);
  if (s != ServerStatus::kOk) {
    ++counters_.refused;
    (void)server_.set_continuous();
  }
}

void SensorModes::chunk() noexcept {
  const auto n = static_cast<std::uint16_t>(std::min<std::uint32_t>(remaining_, SickSensorServer::kMaxBatch));
  if (server_.request_batch(n) != ServerStatus::kOk) {
    ++counters_.refused;
    remaining_ = 0;
    resume();
  }
}

void SensorModes::set_rate(std::uint16_t scans_per_second) noexcept {
  if (scans_per_second != 1 && scans_per_second != 5 && scans_per_second != 30) {
    ++counters_.refused;
    return;
  }
  resume_mode_ = Mode::kRate;
  resume_value_ = scans_per_second;
  streaming_ = true;
  if (!collecting()) resume();
}

void SensorModes::set_averaging(std::uint8_t scans) noexcept {
  if (scans <= 1) {
    resume_mode_ = Mode::kContinuous;
    resume_value_ = 0;
  } else {
    resume_mode_ = Mode::kMean;
    resume_value_ = scans;
  }
  if (!collecting()) resume();
}

void SensorModes::set_continuous(bool on) noexcept {
  streaming_ = on;
  if (on && resume_mode_ == Mode::kRate) {
    resume_mode_ = Mode::kContinuous;
    resume_value_ = 0;
  }
  if (!collecting()) resume();
}

void SensorModes::request_batch(std::uint16_t scans) noexcept {
  if (scans == 0) {
    ++counters_.refused;
    return;
  }
  if (single_) {
    ++counters_.refused;  // a view is under way: its scans come first
    return;
  }
  remaining_ = scans;
  chunk();
}

void SensorModes::request_single_scan() noexcept {
  if (remaining_ > 0) {
    ++counters_.batches_cut;
    remaining_ = 0;
  }
  single_ = true;
  if (server_.request_batch(1) != ServerStatus::kOk) {
    ++counters_.refused;
    single_ = false;
    resume();
  }
}

void SensorModes::batch_sent(std::size_t scans) noexcept {
  if (single_) {
    single_ = false;
    resume();
    return;
  }
  remaining_ = scans >= remaining_ ? 0 : remaining_ - static_cast<std::uint32_t>(scans);
  if (remaining_ > 0) {
    chunk();
  } else {
    resume();
  }
}

}  // namespace nbvscout::app
