// OccupancyGrid: a floor plan as a raster of free / occupied / unknown cells,
// the common form of every map source (ROS map_server images, rasterised
// HouseExpo contours) before its walls are traced into polygons.
//
// Cell (ix, iy) covers [ix, ix + 1) x [iy, iy + 1) in cell units, iy counted
// from the bottom row (y up, as in the world); the world pose of the lower-
// left corner of cell (0, 0) is `origin` (ROS map_server's "origin").
//
// Memory: one byte per cell. Complexity: at/set/to_world O(1), count O(cells).
#pragma once

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "core/pose2.hpp"
#include "core/vec2.hpp"
#include "sim/world/geometry.hpp"

namespace nbvscout::world {

enum class Cell : std::uint8_t { kFree, kOccupied, kUnknown };

// The largest grid (and map bitmap) a map file may make: 65535 cells a side
// and 2^26 cells in all (64 MiB of cells, 8192 x 8192; the largest shared map
// is 1000 x 898), checked before anything is allocated for it.
inline constexpr int kMaxGridSide = 65535;
inline constexpr std::size_t kMaxGridCells = std::size_t{1} << 26;

class OccupancyGrid {
 public:
  OccupancyGrid() = default;
  // All cells start unknown. resolution: metres per cell.
  OccupancyGrid(int width, int height, double resolution, core::Pose2 origin)
      : width_(width), height_(height), resolution_(resolution), origin_(origin),
        cells_(static_cast<std::size_t>(width) * static_cast<std::size_t>(height), Cell::kUnknown) {}

  [[nodiscard]] int width() const noexcept { return width_; }
  [[nodiscard]] int height() const noexcept { return height_; }
  [[nodiscard]] double resolution() const noexcept { return resolution_; }
  [[nodiscard]] const core::Pose2& origin() const noexcept { return origin_; }

  [[nodiscard]] Cell at(int ix, int iy) const noexcept { return cells_[index(ix, iy)]; }
  void set(int ix, int iy, Cell c) noexcept { cells_[index(ix, iy)] = c; }
  // Outside the grid counts as not free.
  [[nodiscard]] bool free(int ix, int iy) const noexcept {
    return ix >= 0 && iy >= 0 && ix < width_ && iy < height_ && at(ix, iy) == Cell::kFree;
  }
  [[nodiscard]] std::size_t count(Cell c) const noexcept {
    std::size_t n = 0;
    for (const Cell v : cells_) n += v == c ? 1U : 0U;
    return n;
  }

  // World point of grid coordinates (u, v) in cell units from the lower-left
  // corner of cell (0, 0).
  [[nodiscard]] core::Vec2 to_world(double u, double v) const noexcept {
    const double c = std::cos(origin_.theta);
    const double s = std::sin(origin_.theta);
    const double x = u * resolution_;
    const double y = v * resolution_;
    return {origin_.x + c * x - s * y, origin_.y + s * x + c * y};
  }

 private:
  [[nodiscard]] std::size_t index(int ix, int iy) const noexcept {
    return static_cast<std::size_t>(iy) * static_cast<std::size_t>(width_) + static_cast<std::size_t>(ix);
  }

  int width_ = 0;
  int height_ = 0;
  double resolution_ = 0.0;
  core::Pose2 origin_;
  std::vector<Cell> cells_;
};

}  // namespace nbvscout::world
