// Exact Euclidean distance from a point to a segment, the measure in which
// the fitter's epsilon bound is stated and checked.
#pragma once

#include <algorithm>
#include <cmath>

namespace nbvscout::fit {

[[nodiscard]] inline double distance_to_segment(double px, double py, double ax, double ay, double bx,
                                                double by) noexcept {
  const double dx = bx - ax;
  const double dy = by - ay;
  const double len2 = dx * dx + dy * dy;
  double t = 0.0;
  if (len2 > 0.0) t = std::clamp(((px - ax) * dx + (py - ay) * dy) / len2, 0.0, 1.0);
  return std::hypot(px - (ax + t * dx), py - (ay + t * dy));
}

}  // namespace nbvscout::fit
