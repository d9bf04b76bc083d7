// SensorParams: the range-sensing model the payloads carry, in SI units. The
// link's points and poses are core::Point2f and core::Pose2 (REP-103 axes,
// x forward, y left, angles counter-clockwise); this header includes them
// for the payloads. No behaviour, no memory beyond the fields.
#pragma once

#include "core/point2f.hpp"
#include "core/pose2.hpp"

namespace nbvscout::link {

// The range-sensing model of Gonzalez-Banos et al. (1999): field of view
// alpha, minimal range r, maximal range R, maximal incidence angle eta.
struct SensorParams {
  double fov_rad = 0.0;
  double min_range_m = 0.0;
  double max_range_m = 0.0;
  double max_incidence_rad = 0.0;
};

}  // namespace nbvscout::link
