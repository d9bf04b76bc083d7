// RegionRaster: a polygonal region as a bitmap of its connected components,
// for constant-time "which part of the region is this point in" tests in the
// free-edge observability search (FreeEdgeCloser), which asks that question
// at thousands of points per plan and asks the exact (and costly) path query
// once per component.
// The region (Clipper paths in integer mm, even-odd, as FreeSpaceGraph's
// goal region) is sampled at cell centres by a scanline fill: each row's
// crossings with the paths' edges are sorted and the cells between pairs
// are set. The cells are then labelled by 4-connected component (a flood
// fill with an explicit stack), so that the parts of the region the robot
// cannot reach (a room behind a doorway narrower than the robot) are told
// apart from its own. A pinch narrower than a cell may be joined or cut:
// callers decide a component with the exact graph (FreeSpaceGraph).
//
// Memory: four bytes per cell of the region's bounding box (cells grow so
// that there are at most kMaxCells), plus the crossings of one row and the
// flood-fill stack. Complexity: build O(cells + rows * edges crossing a
// row * log); component() O(1).
#pragma once

#include <polyclipping/clipper.hpp>

#include <cstddef>
#include <cstdint>
#include <vector>

#include "core/vec2.hpp"

namespace nbvscout::nbv {

class RegionRaster {
 public:
  static constexpr std::size_t kMaxCells = std::size_t{1} << 22;

  // Rasterises `region_mm` (even-odd) at `cell_m` (> 0) and labels its components.
  void build(const ClipperLib::Paths& region_mm, double cell_m);

  // The component (1..components()) whose cell holds q; 0 outside the region.
  [[nodiscard]] std::uint32_t component(core::Vec2 q) const noexcept;
  [[nodiscard]] std::uint32_t components() const noexcept { return components_; }
  [[nodiscard]] std::size_t cells_in(std::uint32_t component) const noexcept;
  [[nodiscard]] double cell_m() const noexcept { return cell_; }

 private:
  [[nodiscard]] bool cell_of(core::Vec2 q, std::size_t& x, std::size_t& y) const noexcept;

  double cell_ = 1.0;
  core::Vec2 origin_;
  std::size_t nx_ = 0;
  std::size_t ny_ = 0;
  std::vector<std::uint32_t> cells_;  // 0 outside, else the component's label
  std::uint32_t components_ = 0;
  std::vector<std::size_t> sizes_;     // cells per component, [0] unused
  std::vector<double> row_crossings_;
  std::vector<std::size_t> stack_;
};

}  // namespace nbvscout::nbv
