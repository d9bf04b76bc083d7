// SegmentGrid: a uniform grid over segments' bounding boxes, so that the
// segments near a box are found without scanning them all (alignment looks
// up model walls near each local segment; merging looks up input edges near
// each output edge). Cells are stored compressed (CSR): a count pass, a
// prefix sum, a fill pass. The cell size grows if the bounds would need more
// than kMaxCells cells.
//
// Memory: O(c + k) for c cells and k (segment, cell) pairs. Complexity:
// build O(c + k); query O(cells in the box + segments found).
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "core/vec2.hpp"

namespace nbvscout::layout {

class SegmentGrid {
 public:
  static constexpr std::size_t kMaxCells = std::size_t{1} << 22;

  explicit SegmentGrid(double cell_size) noexcept : cell_(cell_size) {}

  // Segment i runs from a[i] to b[i].
  void build(std::span<const core::Vec2> a, std::span<const core::Vec2> b);

  // Calls visit(i) once for each segment whose box shares a cell with
  // [lo, hi]: every segment whose box meets it, and maybe some within a cell.
  template <typename Visit>
  void query(core::Vec2 lo, core::Vec2 hi, Visit&& visit) {
    if (items_.empty()) return;
    if (++stamp_ == 0) {
      seen_.assign(seen_.size(), 0);
      stamp_ = 1;
    }
    const std::size_t x0 = cell_x(lo.x);
    const std::size_t x1 = cell_x(hi.x);
    const std::size_t y0 = cell_y(lo.y);
    const std::size_t y1 = cell_y(hi.y);
    for (std::size_t y = y0; y <= y1; ++y) {
      for (std::size_t x = x0; x <= x1; ++x) {
        const std::size_t c = y * nx_ + x;
        for (std::uint32_t k = offsets_[c]; k < offsets_[c + 1]; ++k) {
          const std::uint32_t i = items_[k];
          if (seen_[i] == stamp_) continue;
          seen_[i] = stamp_;
          visit(static_cast<std::size_t>(i));
        }
      }
    }
  }

 private:
  [[nodiscard]] std::size_t cell_x(double x) const noexcept;
  [[nodiscard]] std::size_t cell_y(double y) const noexcept;

  double cell_;
  double used_cell_ = 1.0;
  core::Vec2 origin_;
  std::size_t nx_ = 0;
  std::size_t ny_ = 0;
  std::vector<std::uint32_t> offsets_;
  std::vector<std::uint32_t> items_;
  std::vector<std::uint32_t> seen_;
  std::uint32_t stamp_ = 0;
};

}  // namespace nbvscout::layout
