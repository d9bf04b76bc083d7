#include "sim/lms_emulator/carmen_scan_source.hpp"

#include <algorithm>
#include <cmath>

namespace nbvscout::lms_emulator {

CarmenScanSource::CarmenScanSource(const std::string& path, ReplayClock clock,
                                   carmen::BearingConvention convention, double max_range_m)
    : clock_(clock), convention_(convention), max_range_(max_range_m) {
  auto log = carmen::read_log(path, error_);
  if (!log) return;
  log_ = std::move(*log);
  if (log_.scans.empty()) {
    error_ = path + ": no FLASER scans";
    return;
  }
  // File order, with offsets clamped to be non-decreasing (some logs print
  // coarse timestamps; csail's are all equal, which then replays at the
  // sensor rate).
  const double t0 = log_.scans.front().timestamp;
  double last = 0.0;
  for (const auto& s : log_.scans) {
    last = std::max(last, s.timestamp - t0);
    recorded_offset_.push_back(last);
  }
}

bool CarmenScanSource::scan_at(double t_s, const BeamGeometry& g, std::span<float> ranges_m) {
  if (log_.scans.empty()) return false;
  std::size_t index = 0;
  const double span = recorded_offset_.back();
  if (clock_ == ReplayClock::kRecorded && span > 0.0) {
    const double t = std::fmod(t_s, span);
    const auto it = std::upper_bound(recorded_offset_.begin(), recorded_offset_.end(), t);
    index = static_cast<std::size_t>(std::max<long>(0, (it - recorded_offset_.begin()) - 1));
  } else {
    index = next_;
    next_ = (next_ + 1) % log_.scans.size();
  }
  last_index_ = index;
  ++served_;
  const carmen::LaserRecord& rec = log_.scans[index];
  const std::size_t n = rec.ranges.size();
  if (n < 2) return false;
  const carmen::ScanGeometry lg = carmen::geometry_for(n, convention_);
  for (std::size_t i = 0; i < g.beams && i < ranges_m.size(); ++i) {
    const double bearing = g.angle_min + static_cast<double>(i) * g.increment;
    const double k = std::round((bearing - lg.angle_min) / lg.angle_increment);
    if (k < 0.0 || k > static_cast<double>(n - 1)) {
      ranges_m[i] = std::nanf("");
      continue;
    }
    ranges_m[i] = core::sanitize_range(rec.ranges[static_cast<std::size_t>(k)], 0.0, max_range_);
  }
  return true;
}

}  // namespace nbvscout::lms_emulator
