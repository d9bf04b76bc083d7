// Conversions between world rings (metres, double) and Clipper's integer
// polygons. Clipper computes exactly on integers; the world simulator works
// in millimetres, which keeps every map here far inside Clipper's range and
// rounds a coordinate by at most 0.5 mm. O(points) each, allocating.
#pragma once

#include <polyclipping/clipper.hpp>

#include <cmath>
#include <span>
#include <vector>

#include "core/vec2.hpp"
#include "sim/world/geometry.hpp"

namespace nbvscout::world {

inline constexpr double kClipperUnitsPerMetre = 1000.0;

[[nodiscard]] inline ClipperLib::cInt to_clipper_units(double metres) noexcept {
  return static_cast<ClipperLib::cInt>(std::llround(metres * kClipperUnitsPerMetre));
}

[[nodiscard]] inline ClipperLib::Path to_clipper(const Ring& ring) {
  ClipperLib::Path path;
  path.reserve(ring.size());
  for (const core::Vec2& p : ring) path.emplace_back(to_clipper_units(p.x), to_clipper_units(p.y));
  return path;
}

[[nodiscard]] inline ClipperLib::Paths to_clipper(std::span<const Ring> rings) {
  ClipperLib::Paths paths;
  paths.reserve(rings.size());
  for (const Ring& r : rings) paths.push_back(to_clipper(r));
  return paths;
}

[[nodiscard]] inline Ring from_clipper(const ClipperLib::Path& path) {
  Ring ring;
  ring.reserve(path.size());
  for (const ClipperLib::IntPoint& p : path) {
    ring.push_back({static_cast<double>(p.X) / kClipperUnitsPerMetre, static_cast<double>(p.Y) / kClipperUnitsPerMetre});
  }
  return ring;
}

// Area in square metres of paths oriented as Clipper outputs them (outer
// boundaries positive, holes negative).
[[nodiscard]] inline double area_m2(const ClipperLib::Paths& paths) {
  double mm2 = 0.0;
  for (const ClipperLib::Path& p : paths) mm2 += ClipperLib::Area(p);
  return mm2 / (kClipperUnitsPerMetre * kClipperUnitsPerMetre);
}

}  // namespace nbvscout::world
