// SegmentGrid: a uniform grid over the wall segments, the spatial index of
// the ray caster and of the collision checker.
//
// Each cell lists the segments whose bounding box overlaps it (compressed
// rows: one offset per cell, one index per listing). A ray walks the cells it
// crosses in order (Amanatides & Woo 1987) and stops at the first cell whose
// far boundary lies beyond the nearest hit found so far, so its cost grows
// with the cells crossed up to the hit, not with the walls in the map. A
// swept-disc (capsule) query visits the cells of its bounding box.
//
// Memory: (cells + 1) * 4 bytes of offsets, 4 bytes per (segment, cell)
// listing, 32 bytes per segment. Build O(segments * cells each covers);
// raycast O(cells crossed * segments per cell); touches O(cells in the box
// * segments per cell). Queries are const, allocate nothing, throw nothing.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "core/vec2.hpp"
#include "sim/world/geometry.hpp"

namespace nbvscout::world {

struct RayHit {
  double range = 0.0;  // metres along the ray to the first wall
  // |cos| of the angle between the ray and the wall's normal (1 head-on, 0 grazing).
  double cos_incidence = 0.0;
  std::uint32_t segment = 0;  // index into segments()
  bool hit = false;
};

class SegmentGrid {
 public:
  SegmentGrid() = default;
  // cell_size: metres, > 0. Cells are capped at 2^22 (the size grows if needed).
  SegmentGrid(std::span<const Segment> segments, double cell_size);

  // First wall along origin + t * direction, 0 <= t <= max_range. `direction`
  // must be a unit vector.
  [[nodiscard]] RayHit raycast(core::Vec2 origin, core::Vec2 direction, double max_range) const noexcept;

  // True when some wall comes closer than `radius` to the segment [a, b] (a
  // disc of that radius swept from a to b would touch it).
  [[nodiscard]] bool touches(core::Vec2 a, core::Vec2 b, double radius) const noexcept;

  [[nodiscard]] std::span<const Segment> segments() const noexcept { return segments_; }
  [[nodiscard]] double cell_size() const noexcept { return cell_; }
  [[nodiscard]] int columns() const noexcept { return nx_; }
  [[nodiscard]] int rows() const noexcept { return ny_; }
  [[nodiscard]] std::size_t listings() const noexcept { return items_.size(); }

 private:
  [[nodiscard]] int column(double x) const noexcept;
  [[nodiscard]] int row(double y) const noexcept;
  [[nodiscard]] std::span<const std::uint32_t> cell(int ix, int iy) const noexcept;

  std::vector<Segment> segments_;
  core::Vec2 lo_;
  double cell_ = 1.0;
  int nx_ = 0;
  int ny_ = 0;
  std::vector<std::uint32_t> offsets_;  // (nx * ny + 1), into items_
  std::vector<std::uint32_t> items_;
};

}  // namespace nbvscout::world
