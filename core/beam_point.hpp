// BeamPoint: one beam of a scan turned into a point of the sensor frame
// (REP-103), with its range, bearing and place in the scan. The fitter's
// clusterer builds these from a core::Scan.
//
// Memory: 40 bytes. Complexity: none (no behaviour).
#pragma once

#include <cstdint>

namespace nbvscout::core {

struct BeamPoint {
  double x = 0.0;        // metres
  double y = 0.0;        // metres
  double r = 0.0;        // metres
  double bearing = 0.0;  // radians
  std::uint16_t beam = 0;
};

}  // namespace nbvscout::core
