// CarmenScanSource: replays the real scans of a CARMEN log (sim/carmen).
//
// Two clocks: kSensorRate hands out the log's next scan at every sensor
// period (the log played as if the LMS had seen its scans back to back);
// kRecorded hands out, at emulator time t, the last scan recorded at or
// before log start + t (the sensor keeps streaming it until the next one),
// so the replay keeps the log's own timing. Both wrap at the end of the log.
// Each log scan is resampled to the emulated sensor's beams by nearest
// bearing (BearingConvention for 180/360-beam logs as in sim/carmen);
// readings at or beyond max_range_m become +inf, no object within range
// (the log's max-range readings).
//
// Memory: the whole log (it is read at start-up). scan_at() is O(beams).
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "offboard/carmen/carmen_log.hpp"
#include "sim/lms_emulator/scan_source.hpp"

namespace nbvscout::lms_emulator {

enum class ReplayClock : std::uint8_t { kSensorRate, kRecorded };

class CarmenScanSource final : public ScanSource {
 public:
  // Reads the log; check ok() / error().
  CarmenScanSource(const std::string& path, ReplayClock clock, carmen::BearingConvention convention,
                   double max_range_m);

  [[nodiscard]] bool ok() const noexcept { return !log_.scans.empty(); }
  [[nodiscard]] const std::string& error() const noexcept { return error_; }
  [[nodiscard]] std::size_t size() const noexcept { return log_.scans.size(); }
  [[nodiscard]] std::size_t served() const noexcept { return served_; }

  bool scan_at(double t_s, const BeamGeometry& g, std::span<float> ranges_m) override;

  // The log scan scan_at() used last.
  [[nodiscard]] std::size_t last_index() const noexcept { return last_index_; }

 private:
  carmen::Log log_;
  std::string error_;
  ReplayClock clock_;
  carmen::BearingConvention convention_;
  double max_range_;
  std::vector<double> recorded_offset_;  // seconds since the first scan, file order
  std::size_t next_ = 0;
  std::size_t last_index_ = 0;
  std::size_t served_ = 0;
};

}  // namespace nbvscout::lms_emulator
