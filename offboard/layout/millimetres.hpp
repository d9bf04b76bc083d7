// Conversion between the layout's metres and the integer millimetres in
// which Clipper (libpolyclipping, ClipperLib::cInt) computes polygon unions
// and offsets exactly. A millimetre is far below the sensor's noise (~1 cm)
// and the fitter's 2.5 cm bound, and 64-bit integers cover any building.
//
// Memory: none. Complexity: O(1).
#pragma once

#include <polyclipping/clipper.hpp>

#include <cmath>

#include "core/vec2.hpp"

namespace nbvscout::layout {

inline constexpr double kMillimetresPerMetre = 1000.0;

[[nodiscard]] inline ClipperLib::cInt to_mm(double metres) noexcept {
  return static_cast<ClipperLib::cInt>(std::llround(metres * kMillimetresPerMetre));
}
[[nodiscard]] inline ClipperLib::IntPoint to_mm(core::Vec2 p) noexcept { return {to_mm(p.x), to_mm(p.y)}; }
[[nodiscard]] inline double to_m(ClipperLib::cInt mm) noexcept {
  return static_cast<double>(mm) / kMillimetresPerMetre;
}
[[nodiscard]] inline core::Vec2 to_m(const ClipperLib::IntPoint& p) noexcept { return {to_m(p.X), to_m(p.Y)}; }

}  // namespace nbvscout::layout
