// SegmentGrid: uniform-grid bucketing of plane segments, the one spatial
// index of the layout code (alignment, merging), the NBV planner (view
// estimates, sight lines) and the world simulator (ray casts, collisions).
//
// The grid spans the segments' bounding box in square cells (the cell grows
// by doubling while the box would need more than kMaxCells). A segment is
// filed in every cell of its bounding box, grown by `padding_m`; with
// `only_reached_cells` a cell of that box is skipped when the segment passes
// farther than half a cell diagonal (plus the padding) from its centre. The
// cells are stored compressed (CSR: a count pass, a prefix sum, a fill pass).
// Two queries:
// - a box query visits the cells that meet an axis-aligned box;
// - an ordered walk visits the cells a ray p + t d, t in [0, t_max], passes
//   through, in increasing t (J. Amanatides and A. Woo, "A Fast Voxel
//   Traversal Algorithm for Ray Tracing", Eurographics 1987): the ray is
//   clipped to the grid's box, then each step crosses the nearer of the next
//   vertical and next horizontal cell boundary. The caller may stop after any
//   cell (the first wall hit ends a ray cast), so a ray costs the cells it
//   crosses up to its end or its stop, not the segments in the grid.
// The const forms hand out each cell's list of segment indices (a segment
// filed in several cells comes once per cell); query() and walk() report each
// segment once per call (a stamp per segment, hence non-const).
//
// Memory: 4 bytes per cell plus 4, 4 bytes per (segment, cell) listing, 4
// bytes per segment (stamps). Complexity: build O(segments + cells +
// listings); box query O(cells in the box + listings in them); walk O(cells
// crossed + listings in them). Queries allocate nothing and throw nothing.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <span>
#include <vector>

#include "core/vec2.hpp"

namespace nbvscout::layout {

struct SegmentGridOptions {
  double cell_size_m = 0.5;  // requested cell edge, > 0 (grows if the box needs more than kMaxCells)
  // Each segment's box grows by this much on every side before it is filed
  // (the planner's 1 mm keeps a walk's rounding at a cell corner from missing one).
  double padding_m = 0.0;
  // Skip the cells of a segment's box that the segment does not reach (fewer
  // listings for diagonal walls; the simulator's ray caster uses it).
  bool only_reached_cells = false;
};

class SegmentGrid {
 public:
  static constexpr std::size_t kMaxCells = std::size_t{1} << 22;

  SegmentGrid() noexcept = default;
  explicit SegmentGrid(SegmentGridOptions options) noexcept
      : options_(options), cell_(options.cell_size_m > 0.0 ? options.cell_size_m : 1.0) {}
  explicit SegmentGrid(double cell_size_m) noexcept : SegmentGrid(SegmentGridOptions{cell_size_m}) {}

  // Segment i runs from a[i] to b[i] (the shorter span's length of them).
  void build(std::span<const core::Vec2> a, std::span<const core::Vec2> b);

  // Calls on_cell(indices) for each cell meeting the box [lo, hi], row by
  // row; stops when it returns true.
  template <typename OnCell>
  void for_each_cell_in_box(core::Vec2 lo, core::Vec2 hi, OnCell&& on_cell) const {
    if (items_.empty()) return;
    const std::size_t x0 = column(lo.x);
    const std::size_t x1 = column(hi.x);
    const std::size_t y0 = row(lo.y);
    const std::size_t y1 = row(hi.y);
    for (std::size_t y = y0; y <= y1; ++y) {
      for (std::size_t x = x0; x <= x1; ++x) {
        if (on_cell(cell(x, y))) return;
      }
    }
  }

  // Calls on_cell(indices, t_exit) for each cell that p + t d, t in
  // [0, t_max], passes through inside the grid, in increasing t; t_exit is
  // where the ray leaves that cell (at most t_max). Stops when it returns true.
  template <typename OnCell>
  void walk_cells(core::Vec2 p, core::Vec2 d, double t_max, OnCell&& on_cell) const {
    if (items_.empty() || !(t_max > 0.0)) return;
    // Clip the ray to the grid's box (slab method; an axis along which both
    // ends lie inside the box clips nothing, and costs no division).
    double t0 = 0.0;
    double t1 = t_max;
    const double o[2] = {p.x, p.y};
    const double dv[2] = {d.x, d.y};
    const double lo[2] = {origin_.x, origin_.y};
    const double up[2] = {origin_.x + static_cast<double>(nx_) * cell_, origin_.y + static_cast<double>(ny_) * cell_};
    for (int k = 0; k < 2; ++k) {
      const bool start_in = o[k] >= lo[k] && o[k] <= up[k];
      if (dv[k] == 0.0) {
        if (!start_in) return;
        continue;
      }
      const double end = o[k] + t_max * dv[k];
      if (start_in && end >= lo[k] && end <= up[k]) continue;
      double ta = (lo[k] - o[k]) / dv[k];
      double tb = (up[k] - o[k]) / dv[k];
      if (ta > tb) std::swap(ta, tb);
      t0 = std::max(t0, ta);
      t1 = std::min(t1, tb);
    }
    if (t0 > t1) return;
    const core::Vec2 entry = p + t0 * d;
    std::size_t ix = column(entry.x);
    std::size_t iy = row(entry.y);
    const bool up_x = d.x > 0.0;
    const bool up_y = d.y > 0.0;
    // Steps of +1 or -1 in unsigned arithmetic: stepping below 0 wraps past
    // the grid's size, so one comparison bounds both ends.
    const std::size_t step_x = up_x ? 1 : std::numeric_limits<std::size_t>::max();
    const std::size_t step_y = up_y ? 1 : std::numeric_limits<std::size_t>::max();
    constexpr double kInf = std::numeric_limits<double>::infinity();
    const double delta_x = d.x != 0.0 ? cell_ / std::abs(d.x) : kInf;
    const double delta_y = d.y != 0.0 ? cell_ / std::abs(d.y) : kInf;
    double next_x =
        d.x != 0.0 ? (origin_.x + static_cast<double>(ix + (up_x ? 1 : 0)) * cell_ - p.x) / d.x : kInf;
    double next_y =
        d.y != 0.0 ? (origin_.y + static_cast<double>(iy + (up_y ? 1 : 0)) * cell_ - p.y) / d.y : kInf;
    while (true) {
      const double exit_t = std::min(next_x, next_y);
      if (on_cell(cell(ix, iy), std::min(exit_t, t_max)) || exit_t > t1) return;
      if (next_x < next_y) {
        ix += step_x;
        if (ix >= nx_) return;
        next_x += delta_x;
      } else {
        iy += step_y;
        if (iy >= ny_) return;
        next_y += delta_y;
      }
    }
  }

  // Calls visit(i) once for each segment filed in a cell meeting [lo, hi]:
  // every segment whose (padded) box meets it, and maybe some within a cell.
  template <typename Visit>
  void query(core::Vec2 lo, core::Vec2 hi, Visit&& visit) {
    next_stamp();
    for_each_cell_in_box(lo, hi, [&](std::span<const std::uint32_t> items) {
      report_new(items, visit);
      return false;
    });
  }

  // Walks the cells met by p + t (q - p), t in [0, 1], in increasing t. In
  // each cell, visit(i) is called for the segments filed there and not yet
  // reported; then done(t_exit), with t_exit the parameter where the walk
  // leaves the cell (1 for the cell of q); the walk stops when it returns true.
  template <typename Visit, typename Done>
  void walk(core::Vec2 p, core::Vec2 q, Visit&& visit, Done&& done) {
    next_stamp();
    walk_cells(p, q - p, 1.0, [&](std::span<const std::uint32_t> items, double t_exit) {
      report_new(items, visit);
      return static_cast<bool>(done(t_exit));
    });
  }

  [[nodiscard]] double cell_size() const noexcept { return cell_; }  // the cell edge in use, metres
  [[nodiscard]] std::size_t columns() const noexcept { return nx_; }
  [[nodiscard]] std::size_t rows() const noexcept { return ny_; }
  [[nodiscard]] std::size_t listings() const noexcept { return items_.size(); }

 private:
  [[nodiscard]] std::size_t column(double x) const noexcept { return clamp_cell((x - origin_.x) / cell_, nx_); }
  [[nodiscard]] std::size_t row(double y) const noexcept { return clamp_cell((y - origin_.y) / cell_, ny_); }
  [[nodiscard]] static std::size_t clamp_cell(double u, std::size_t n) noexcept {
    const double c = std::floor(u);
    if (!(c > 0.0)) return 0;  // also NaN
    if (c >= static_cast<double>(n - 1)) return n - 1;
    return static_cast<std::size_t>(c);
  }
  [[nodiscard]] std::span<const std::uint32_t> cell(std::size_t x, std::size_t y) const noexcept {
    const std::size_t c = y * nx_ + x;
    return std::span<const std::uint32_t>(items_).subspan(offsets_[c], offsets_[c + 1] - offsets_[c]);
  }
  void next_stamp() noexcept {
    if (++stamp_ == 0) {
      std::fill(seen_.begin(), seen_.end(), 0U);
      stamp_ = 1;
    }
  }
  template <typename Visit>
  void report_new(std::span<const std::uint32_t> items, Visit& visit) {
    for (const std::uint32_t i : items) {
      if (seen_[i] == stamp_) continue;
      seen_[i] = stamp_;
      visit(static_cast<std::size_t>(i));
    }
  }

  SegmentGridOptions options_;
  double cell_ = 0.5;
  core::Vec2 origin_;
  std::size_t nx_ = 1;
  std::size_t ny_ = 1;
  std::vector<std::uint32_t> offsets_{0, 0};  // nx * ny + 1, into items_
  std::vector<std::uint32_t> items_;
  std::vector<std::uint32_t> seen_;
  std::uint32_t stamp_ = 0;
};

}  // namespace nbvscout::layout
