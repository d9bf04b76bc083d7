// ScanSource: where a laser emulator gets its ranges. One call fills one
// scan taken now: ranges[i] is the range (metres, NaN for no return) of the
// beam at bearing angle_min + i * angle_increment (radians, sensor frame,
// REP-103, counter-clockwise from the sensor's x axis). Implementations are
// onboard-style: no allocation, no exceptions, no blocking.
#pragma once

#include <span>

namespace nbvscout::world {

class ScanSource {
 public:
  ScanSource() = default;
  ScanSource(const ScanSource&) = delete;
  ScanSource& operator=(const ScanSource&) = delete;
  virtual ~ScanSource() = default;

  virtual void scan(double angle_min, double angle_increment, std::span<float> ranges) noexcept = 0;
};

}  // namespace nbvscout::world
