// SickSensorServer: the seed system's Sick sensor server (Gonzalez-Banos et
// al. 1999, section 5) on a fixed memory budget. It lets clients treat the
// LMS as an ideal sensor:
//   - continuous mode: every scan the LMS streams;
//   - speed modes of 1, 5 and 30 scans/s: the continuous stream decimated by
//     a RateDecimator, always handing out the newest complete scan;
//   - batch: the next N consecutive scans, handed out together;
//   - averaging by the sensor's electronics: the LMS is switched to the
//     0x20 0x26 n mean-values mode and its 0xB6 telegrams are handed out;
//   - real-time polyline fitting (onboard/fit, epsilon 2.5 cm by default),
//     so a client can take polylines instead of raw scans.
// The server is a ScanSink fed by the LmsDriver in the same loop; it never
// touches the port. wanted_output() tells the loop which output mode the LMS
// must be in (the loop passes it to LmsDriver::request_output()).
//
// Memory: the fitter (about 40 KiB), one latest ServedScan and kMaxBatch
// more for a batch (about 8 KiB each), all inline: construct it once, at
// initialisation, on the heap (about 180 KiB). on_scan() is O(beams) plus
// the fit (O(n log n) typical); every other call is O(1). Nothing
// allocates after construction and nothing throws.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <span>

#include "onboard/fit/fit_params.hpp"
#include "onboard/fit/scan_fitter.hpp"
#include "onboard/sensor_server/rate_decimator.hpp"
#include "onboard/sensor_server/served_scan.hpp"
#include "onboard/sick/lms_scan.hpp"
#include "onboard/sick/scan_sink.hpp"
#include "onboard/sick/lms_session.hpp"

namespace nbvscout::sensor_server {

enum class Mode : std::uint8_t { kContinuous, kRate, kBatch, kMean };

enum class [[nodiscard]] ServerStatus : std::uint8_t { kOk, kBadRate, kBadBatch, kBadMean, kBadFitParams };
[[nodiscard]] const char* describe(ServerStatus s) noexcept;

struct ServerConfig {
  fit::FitParams fit;
  bool fit_polylines = true;
  double rate_tolerance_s = 0.003;
};

class SickSensorServer final : public sick::ScanSink {
 public:
  static constexpr std::size_t kMaxBatch = 16;

  struct Counters {
    std::uint64_t received = 0;  // scans from the driver
    std::uint64_t served = 0;    // scans handed out (latest or batch)
    std::uint64_t skipped = 0;   // decimated away, or not the asked kind
    std::uint64_t batches = 0;
  };

  // Check validate(config.fit) first; an invalid fit configuration is
  // reported by configure_status().
  explicit SickSensorServer(const ServerConfig& config) noexcept;

  [[nodiscard]] ServerStatus configure_status() const noexcept { return config_status_; }

  // Mode requests from clients (the onboard loop, later the radio link).
  ServerStatus set_continuous() noexcept;
  ServerStatus set_rate(std::uint16_t scans_per_second) noexcept;  // 1, 5 or 30
  ServerStatus request_batch(std::uint16_t scans) noexcept;         // 1..kMaxBatch
  ServerStatus set_mean(std::uint8_t scans) noexcept;               // 2..250

  [[nodiscard]] Mode mode() const noexcept { return mode_; }
  [[nodiscard]] sick::OutputMode wanted_output() const noexcept { return wanted_output_; }

  void on_scan(const sick::LmsScan& scan) noexcept override;

  // The newest scan handed out, if its sequence is after `seen`.
  [[nodiscard]] const ServedScan* latest_after(std::uint64_t seen) const noexcept;
  // The completed batch (empty while one is being collected or none asked).
  [[nodiscard]] std::span<const ServedScan> batch() const noexcept;
  [[nodiscard]] bool batch_ready() const noexcept { return batch_count_ > 0 && batch_count_ == batch_size_; }

  [[nodiscard]] const Counters& counters() const noexcept { return counters_; }

 private:
  void serve(const sick::LmsScan& scan, ServedScan& out) noexcept;

  ServerConfig config_;
  ServerStatus config_status_ = ServerStatus::kOk;
  fit::ScanFitter fitter_;
  Mode mode_ = Mode::kContinuous;
  sick::OutputMode wanted_output_{};
  RateDecimator decimator_;
  ServedScan latest_{};
  std::array<ServedScan, kMaxBatch> batch_{};
  std::size_t batch_size_ = 0;
  std::size_t batch_count_ = 0;
  std::uint64_t sequence_ = 0;
  Counters counters_{};
};

}  // namespace nbvscout::sensor_server
