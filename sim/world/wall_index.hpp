// WallIndex: the floor plan's walls in a layout::SegmentGrid (uniform grid,
// box query, Amanatides & Woo ordered walk), the spatial index of the ray
// caster and of the collision checker.
//
// A segment is filed only in the cells of its box that it reaches. A ray
// walks the cells it crosses in order and stops at the first cell whose far
// boundary lies beyond the nearest hit found so far, so its cost grows with
// the cells crossed up to the hit, not with the walls in the map. A
// swept-disc (capsule) query visits the cells of its bounding box.
//
// Memory: the grid's (4 bytes per cell and per listing, 4 per wall) plus 32
// bytes per wall. Build O(walls + cells + listings); raycast O(cells crossed
// * walls per cell); touches O(cells in the box * walls per cell). Queries
// are const, allocate nothing, throw nothing.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "offboard/layout/segment_grid.hpp"
#include "sim/world/geometry.hpp"

namespace nbvscout::world {

struct RayHit {
  double range = 0.0;  // metres along the ray to the first wall
  // |cos| of the angle between the ray and the wall's normal (1 head-on, 0 grazing).
  double cos_incidence = 0.0;
  std::uint32_t segment = 0;  // index into segments()
  bool hit = false;
};

class WallIndex {
 public:
  WallIndex() = default;
  // cell_size: metres, > 0. Cells are capped at 2^22 (the size grows if needed).
  WallIndex(std::span<const Segment> segments, double cell_size);

  // First wall along origin + t * direction, 0 <= t <= max_range. `direction`
  // must be a unit vector.
  [[nodiscard]] RayHit raycast(core::Vec2 origin, core::Vec2 direction, double max_range) const noexcept;

  // True when some wall comes closer than `radius` to the segment [a, b] (a
  // disc of that radius swept from a to b would touch it).
  [[nodiscard]] bool touches(core::Vec2 a, core::Vec2 b, double radius) const noexcept;

  [[nodiscard]] std::span<const Segment> segments() const noexcept { return segments_; }
  [[nodiscard]] double cell_size() const noexcept { return grid_.cell_size(); }
  [[nodiscard]] std::size_t columns() const noexcept { return grid_.columns(); }
  [[nodiscard]] std::size_t rows() const noexcept { return grid_.rows(); }
  [[nodiscard]] std::size_t listings() const noexcept { return grid_.listings(); }

 private:
  std::vector<Segment> segments_;
  layout::SegmentGrid grid_;
};

}  // namespace nbvscout::world
