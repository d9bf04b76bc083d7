// RectangleRoom: the smallest floor plan, an axis-aligned rectangular room
// [0, width] x [0, depth] (metres), for tests and hand runs of the emulator.
// cast() intersects the ray with the four walls: O(1), no memory.
#pragma once

#include <cmath>
#include <limits>

#include "sim/lms_emulator/ray_caster.hpp"

namespace nbvscout::lms_emulator {

class RectangleRoom final : public RayCaster {
 public:
  RectangleRoom(double width_m, double depth_m) noexcept : width_(width_m), depth_(depth_m) {}

  [[nodiscard]] double cast(double x, double y, double angle, double max_range_m) const override {
    const double dx = std::cos(angle);
    const double dy = std::sin(angle);
    double best = std::numeric_limits<double>::infinity();
    auto consider = [&](double t) {
      if (t > 0.0 && t < best) best = t;
    };
    if (std::abs(dx) > 1e-12) {
      consider((0.0 - x) / dx);
      consider((width_ - x) / dx);
    }
    if (std::abs(dy) > 1e-12) {
      consider((0.0 - y) / dy);
      consider((depth_ - y) / dy);
    }
    return best <= max_range_m ? best : std::numeric_limits<double>::infinity();
  }

 private:
  double width_;
  double depth_;
};

}  // namespace nbvscout::lms_emulator
