// RayCaster: the floor-plan side of the ray-cast scan source, the interface
// the world simulator implements. cast() returns the distance (metres) from
// (x, y) along the world direction `angle` (radians, counter-clockwise from
// the world x axis) to the first wall, or +inf if none within max_range_m.
// Implementations state their memory and the cost of one cast.
#pragma once

namespace nbvscout::lms_emulator {

class RayCaster {
 public:
  virtual ~RayCaster() = default;
  [[nodiscard]] virtual double cast(double x, double y, double angle, double max_range_m) const = 0;
};

}  // namespace nbvscout::lms_emulator
