// ScanSource: where the emulated LMS gets its ranges from. The emulator asks
// once per sensor period for the scan at time t (seconds since the emulator
// started) with the sensor's current beam geometry: beam i at bearing
// angle_min + i * increment (REP-103, radians). Implementations: CARMEN log
// replay (carmen_scan_source.hpp) and ray casting a floor plan from a pose
// (raycast_scan_source.hpp), which the world simulator of a later issue fills.
// Each implementation states its memory; scan_at() is O(beams) for both.
#pragma once

#include <cstddef>
#include <span>

namespace nbvscout::lms_emulator {

struct BeamGeometry {
  double angle_min = 0.0;  // radians
  double increment = 0.0;  // radians
  std::size_t beams = 0;
};

class ScanSource {
 public:
  virtual ~ScanSource() = default;
  // Writes geometry.beams ranges (metres, NaN = no echo, +inf = no object
  // within range) into `ranges_m`.
  // False when the source has nothing (e.g. an empty log).
  virtual bool scan_at(double t_s, const BeamGeometry& geometry, std::span<float> ranges_m) = 0;
};

}  // namespace nbvscout::lms_emulator
