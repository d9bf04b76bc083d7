#include "onboard/sensor_server/sick_sensor_server.hpp"

#include <chrono>

namespace nbvscout::sensor_server {

const char* describe(ServerStatus s) noexcept {
  switch (s) {
    case ServerStatus::kOk:
      return "ok";
    case ServerStatus::kBadRate:
      return "speed mode must be 1, 5 or 30 scans/s";
    case ServerStatus::kBadBatch:
      return "batch size must be 1..16 scans";
    case ServerStatus::kBadMean:
      return "sensor averaging takes 2..250 scans";
    case ServerStatus::kBadFitParams:
      return "invalid fit parameters";
  }
  return "unknown";
}

SickSensorServer::SickSensorServer(const ServerConfig& config) noexcept
    : config_(config), fitter_(config.fit) {
  if (fit::validate(config.fit) != fit::ParamError::kOk) {
    config_status_ = ServerStatus::kBadFitParams;
    config_.fit_polylines = false;
  }
}

ServerStatus SickSensorServer::set_continuous() noexcept {
  mode_ = Mode::kContinuous;
  wanted_output_ = {};
  return ServerStatus::kOk;
}

ServerStatus SickSensorServer::set_rate(std::uint16_t scans_per_second) noexcept {
  if (scans_per_second != 1 && scans_per_second != 5 && scans_per_second != 30) return ServerStatus::kBadRate;
  mode_ = Mode::kRate;
  wanted_output_ = {};
  decimator_.configure(static_cast<double>(scans_per_second), config_.rate_tolerance_s);
  return ServerStatus::kOk;
}

ServerStatus SickSensorServer::request_batch(std::uint16_t scans) noexcept {
  if (scans == 0 || scans > kMaxBatch) return ServerStatus::kBadBatch;
  mode_ = Mode::kBatch;
  wanted_output_ = {};
  batch_size_ = scans;
  batch_count_ = 0;
  return ServerStatus::kOk;
}

ServerStatus SickSensorServer::set_mean(std::uint8_t scans) noexcept {
  if (scans < 2 || scans > 250) return ServerStatus::kBadMean;
  mode_ = Mode::kMean;
  wanted_output_ = sick::OutputMode{scans};
  return ServerStatus::kOk;
}

void SickSensorServer::serve(const sick::LmsScan& scan, ServedScan& out) noexcept {
  out.raw = scan;
  out.fitted = config_.fit_polylines;
  if (out.fitted) {
    fitter_.fit(out.raw.scan, out.fit);
  } else {
    out.fit.clear();
  }
  out.sequence = ++sequence_;
  // steady_clock is CLOCK_MONOTONIC, the clock of the read stamps.
  out.ready_ns = std::chrono::duration_cast<std::chrono::nanoseconds>(
                     std::chrono::steady_clock::now().time_since_epoch())
                     .count();
  ++counters_.served;
}

void SickSensorServer::on_scan(const sick::LmsScan& scan) noexcept {
  ++counters_.received;
  switch (mode_) {
    case Mode::kContinuous:
      if (scan.header.averaged_scans > 1) break;
      serve(scan, latest_);
      return;
    case Mode::kRate:
      if (scan.header.averaged_scans > 1 || !decimator_.take(scan.scan.stamp_s)) break;
      serve(scan, latest_);
      return;
    case Mode::kMean:
      if (scan.header.averaged_scans != wanted_output_.mean_of) break;
      serve(scan, latest_);
      return;
    case Mode::kBatch:
      if (scan.header.averaged_scans > 1 || batch_count_ >= batch_size_) break;
      serve(scan, batch_[batch_count_]);
      if (++batch_count_ == batch_size_) ++counters_.batches;
      return;
  }
  ++counters_.skipped;
}

const ServedScan* SickSensorServer::latest_after(std::uint64_t seen) const noexcept {
  if (mode_ == Mode::kBatch || latest_.sequence == 0 || latest_.sequence <= seen) return nullptr;
  return &latest_;
}

std::span<const ServedScan> SickSensorServer::batch() const noexcept {
  if (!batch_ready()) return {};
  return {batch_.data(), batch_count_};
}

}  // namespace nbvscout::sensor_server
