#include "offboard/nbv/ray_grid.hpp"

#include <algorithm>
#include <limits>

namespace nbvscout::nbv {

using core::Vec2;

void RayGrid::build(std::span<const core::Vec2> a, std::span<const core::Vec2> b) {
  const std::size_t n = std::min(a.size(), b.size());
  items_.clear();
  seen_.assign(n, 0);
  stamp_ = 0;
  nx_ = ny_ = 1;
  offsets_.assign(2, 0);
  if (n == 0) return;
  core::Vec2 lo{std::numeric_limits<double>::max(), std::numeric_limits<double>::max()};
  core::Vec2 hi{-lo.x, -lo.y};
  for (std::size_t i = 0; i < n; ++i) {
    lo = {std::min({lo.x, a[i].x, b[i].x}), std::min({lo.y, a[i].y, b[i].y})};
    hi = {std::max({hi.x, a[i].x, b[i].x}), std::max({hi.y, a[i].y, b[i].y})};
  }
  origin_ = lo;
  used_cell_ = cell_;
  const auto cells_for = [&](double c) {
    return (std::floor((hi.x - lo.x) / c) + 1.0) * (std::floor((hi.y - lo.y) / c) + 1.0);
  };
  while (cells_for(used_cell_) > static_cast<double>(kMaxCells)) used_cell_ *= 2.0;
  nx_ = cell_of(hi.x, origin_.x) + 1;
  ny_ = cell_of(hi.y, origin_.y) + 1;
  const auto clamp_x = [&](double v) { return std::clamp(cell_of(v, origin_.x), 0L, nx_ - 1); };
  const auto clamp_y = [&](double v) { return std::clamp(cell_of(v, origin_.y), 0L, ny_ - 1); };
  offsets_.assign(static_cast<std::size_t>(nx_ * ny_) + 1, 0);
  // Boxes grow by 1 mm, so a walk's rounding at a cell corner cannot miss a segment.
  constexpr double eps = 1e-3;
  const auto for_cells = [&](std::size_t i, auto&& f) {
    const long x0 = clamp_x(std::min(a[i].x, b[i].x) - eps);
    const long x1 = clamp_x(std::max(a[i].x, b[i].x) + eps);
    const long y0 = clamp_y(std::min(a[i].y, b[i].y) - eps);
    const long y1 = clamp_y(std::max(a[i].y, b[i].y) + eps);
    for (long y = y0; y <= y1; ++y) {
      for (long x = x0; x <= x1; ++x) f(static_cast<std::size_t>(y * nx_ + x));
    }
  };
  for (std::size_t i = 0; i < n; ++i) for_cells(i, [&](std::size_t c) { ++offsets_[c + 1]; });
  for (std::size_t c = 1; c < offsets_.size(); ++c) offsets_[c] += offsets_[c - 1];
  items_.resize(offsets_.back());
  std::vector<std::uint32_t> fill(offsets_.begin(), offsets_.end() - 1);
  for (std::size_t i = 0; i < n; ++i) {
    for_cells(i, [&](std::size_t c) { items_[fill[c]++] = static_cast<std::uint32_t>(i); });
  }
}

}  // namespace nbvscout::nbv
