// Hand-made worlds for the world simulator's tests, in metres.
#pragma once

#include <vector>

#include "sim/world/floor_plan.hpp"

namespace nbvscout::world::test {

// Counter-clockwise rectangle [x0, x1] x [y0, y1].
inline Ring box(double x0, double y0, double x1, double y1) { return {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}}; }

inline FloorPlan room(double x0, double y0, double x1, double y1, double cell = 0.5) {
  const std::vector<Ring> rings{box(x0, y0, x1, y1)};
  return FloorPlan::from_rings(rings, "room", cell);
}

// Room A [0,4]x[0,3] and room B [5,9]x[0,3] joined by a passage [4,5]x[ylo,yhi]
// through the 1 m wall between them. Area 24 + (yhi - ylo).
inline Ring two_rooms(double ylo = 1.0, double yhi = 2.0) {
  return {{0, 0}, {4, 0}, {4, ylo}, {5, ylo}, {5, 0}, {9, 0}, {9, 3}, {5, 3}, {5, yhi}, {4, yhi}, {4, 3}, {0, 3}};
}

}  // namespace nbvscout::world::test
