// Plain value types shared by the payloads, in SI units and REP-103 axes
// (x forward, y left, angles counter-clockwise). No behaviour, no memory
// beyond their fields.
#pragma once

namespace nbvscout::link {

// A vertex or point in the sensor frame (metres). float: the fitter's type,
// and finer than the 1 mm the link carries.
struct Point2f {
  float x = 0.0F;
  float y = 0.0F;
};

// A pose in the odometry frame (metres, radians).
struct Pose2 {
  double x = 0.0;
  double y = 0.0;
  double theta = 0.0;
};

// The range-sensing model of Gonzalez-Banos et al. (1999): field of view
// alpha, minimal range r, maximal range R, maximal incidence angle eta.
struct SensorParams {
  double fov_rad = 0.0;
  double min_range_m = 0.0;
  double max_range_m = 0.0;
  double max_incidence_rad = 0.0;
};

}  // namespace nbvscout::link
