// RayGrid: a uniform grid over segments for the planner's ray casts and
// sight tests. A segment is filed in every cell its bounding box meets; a
// ray or sight line then visits the cells it passes through, in order along
// it (Amanatides and Woo's grid traversal, 1987), not every cell of its
// box, and may stop after any cell: the first wall hit along a ray, or any
// wall crossed by a sight line, ends the walk, so a ray across open space
// costs O(length / cell) and a blocked sight line little more than its
// first cells. Cells are stored compressed (a count pass, a prefix sum, a
// fill pass); the cell size grows if the bounds would need more than
// kMaxCells cells. Each segment is reported once per walk (a stamp per
// segment).
//
// Memory: O(c + k) for c cells and k (segment, cell) pairs. Complexity:
// build O(c + k); walk O(cells passed + segments filed in them).
#pragma once

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "core/vec2.hpp"

namespace nbvscout::nbv {

class RayGrid {
 public:
  static constexpr std::size_t kMaxCells = std::size_t{1} << 22;

  explicit RayGrid(double cell_size) noexcept : cell_(cell_size) {}

  // Segment i runs from a[i] to b[i].
  void build(std::span<const core::Vec2> a, std::span<const core::Vec2> b);

  // Walks the cells met by p + t * (q - p), t in [0, 1], in increasing t.
  // In each cell, visit(i) is called for the segments filed there and not
  // yet reported; then done(t_exit), with t_exit the parameter where the
  // walk leaves the cell (1 for the last); the walk stops when it returns true.
  template <typename Visit, typename Done>
  void walk(core::Vec2 p, core::Vec2 q, Visit&& visit, Done&& done) {
    if (items_.empty()) return;
    if (++stamp_ == 0) {
      seen_.assign(seen_.size(), 0);
      stamp_ = 1;
    }
    const core::Vec2 d = q - p;
    long cx = cell_of(p.x, origin_.x);
    long cy = cell_of(p.y, origin_.y);
    const long ex = cell_of(q.x, origin_.x);
    const long ey = cell_of(q.y, origin_.y);
    const long sx = d.x > 0.0 ? 1 : -1;
    const long sy = d.y > 0.0 ? 1 : -1;
    const double inf = INFINITY;
    const double dtx = d.x != 0.0 ? used_cell_ / std::abs(d.x) : inf;
    const double dty = d.y != 0.0 ? used_cell_ / std::abs(d.y) : inf;
    const auto first = [&](double pv, double dv, long c, double o) {
      if (dv == 0.0) return inf;
      const double edge = o + static_cast<double>(dv > 0.0 ? c + 1 : c) * used_cell_;
      return (edge - pv) / dv;
    };
    double tx = first(p.x, d.x, cx, origin_.x);
    double ty = first(p.y, d.y, cy, origin_.y);
    const std::size_t steps = static_cast<std::size_t>(std::abs(ex - cx) + std::abs(ey - cy));
    for (std::size_t k = 0;; ++k) {
      if (cx >= 0 && cy >= 0 && cx < nx_ && cy < ny_) {
        const std::size_t c = static_cast<std::size_t>(cy * nx_ + cx);
        for (std::uint32_t j = offsets_[c]; j < offsets_[c + 1]; ++j) {
          const std::uint32_t i = items_[j];
          if (seen_[i] == stamp_) continue;
          seen_[i] = stamp_;
          visit(static_cast<std::size_t>(i));
        }
      }
      const double t_exit = k == steps ? 1.0 : std::min(tx, ty);
      if (done(t_exit) || k >= steps) return;
      if (tx < ty) {
        cx += sx;
        tx += dtx;
      } else {
        cy += sy;
        ty += dty;
      }
    }
  }

 private:
  [[nodiscard]] long cell_of(double v, double origin) const noexcept {
    return static_cast<long>(std::floor((v - origin) / used_cell_));
  }

  double cell_;
  double used_cell_ = 1.0;
  core::Vec2 origin_;
  long nx_ = 0;
  long ny_ = 0;
  std::vector<std::uint32_t> offsets_;
  std::vector<std::uint32_t> items_;
  std::vector<std::uint32_t> seen_;
  std::uint32_t stamp_ = 0;
};

}  // namespace nbvscout::nbv
