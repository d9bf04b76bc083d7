// PoseTrig: a Pose2 with its cosine and sine computed once, for applying one
// pose to many points (the layout's model transforms and alignment).
//
// Memory: four doubles. Complexity: every operation O(1).
#pragma once

#include <cmath>

#include "core/pose2.hpp"
#include "core/vec2.hpp"

namespace nbvscout::core {

struct PoseTrig {
  explicit PoseTrig(const Pose2& p) noexcept : c(std::cos(p.theta)), s(std::sin(p.theta)), x(p.x), y(p.y) {}
  [[nodiscard]] Vec2 apply(Vec2 p) const noexcept { return {c * p.x - s * p.y + x, s * p.x + c * p.y + y}; }
  [[nodiscard]] Vec2 rotate(Vec2 v) const noexcept { return {c * v.x - s * v.y, s * v.x + c * v.y}; }
  double c;
  double s;
  double x;
  double y;
};

}  // namespace nbvscout::core
