// Exact Euclidean distance from a point to a segment, the measure in which
// the fitter's epsilon bound is stated and checked. The squared form avoids a
// square root where only a comparison is needed.
#pragma once

#include <algorithm>
#include <cmath>

namespace nbvscout::fit {

[[nodiscard]] inline double squared_distance_to_segment(double px, double py, double ax, double ay, double bx,
                                                        double by) noexcept {
  const double dx = bx - ax;
  const double dy = by - ay;
  const double len2 = dx * dx + dy * dy;
  double t = 0.0;
  if (len2 > 0.0) t = std::clamp(((px - ax) * dx + (py - ay) * dy) / len2, 0.0, 1.0);
  const double ex = px - (ax + t * dx);
  const double ey = py - (ay + t * dy);
  return ex * ex + ey * ey;
}

[[nodiscard]] inline double distance_to_segment(double px, double py, double ax, double ay, double bx,
                                                double by) noexcept {
  return std::sqrt(squared_distance_to_segment(px, py, ax, ay, bx, by));
}

// A segment prepared for repeated squared-distance queries (one division
// per segment instead of one per query).
class SegmentProbe {
 public:
  SegmentProbe(double ax, double ay, double bx, double by) noexcept
      : ax_(ax), ay_(ay), dx_(bx - ax), dy_(by - ay) {
    const double len2 = dx_ * dx_ + dy_ * dy_;
    inv_len2_ = len2 > 0.0 ? 1.0 / len2 : 0.0;
  }
  [[nodiscard]] double squared_distance(double x, double y) const noexcept {
    const double px = x - ax_;
    const double py = y - ay_;
    const double t = std::clamp((px * dx_ + py * dy_) * inv_len2_, 0.0, 1.0);
    const double ex = px - t * dx_;
    const double ey = py - t * dy_;
    return ex * ex + ey * ey;
  }

 private:
  double ax_;
  double ay_;
  double dx_;
  double dy_;
  double inv_len2_ = 0.0;
};

}  // namespace nbvscout::fit
