#include "offboard/layout/segment_grid.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace nbvscout::layout {

std::size_t SegmentGrid::cell_x(double x) const noexcept {
  const double c = std::floor((x - origin_.x) / used_cell_);
  if (!(c > 0.0)) return 0;
  return std::min(static_cast<std::size_t>(c), nx_ - 1);
}

std::size_t SegmentGrid::cell_y(double y) const noexcept {
  const double c = std::floor((y - origin_.y) / used_cell_);
  if (!(c > 0.0)) return 0;
  return std::min(static_cast<std::size_t>(c), ny_ - 1);
}

void SegmentGrid::build(std::span<const core::Vec2> a, std::span<const core::Vec2> b) {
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
  nx_ = static_cast<std::size_t>(std::floor((hi.x - lo.x) / used_cell_)) + 1;
  ny_ = static_cast<std::size_t>(std::floor((hi.y - lo.y) / used_cell_)) + 1;
  offsets_.assign(nx_ * ny_ + 1, 0);
  const auto for_cells = [&](std::size_t i, auto&& f) {
    const std::size_t x0 = cell_x(std::min(a[i].x, b[i].x));
    const std::size_t x1 = cell_x(std::max(a[i].x, b[i].x));
    const std::size_t y0 = cell_y(std::min(a[i].y, b[i].y));
    const std::size_t y1 = cell_y(std::max(a[i].y, b[i].y));
    for (std::size_t y = y0; y <= y1; ++y) {
      for (std::size_t x = x0; x <= x1; ++x) f(y * nx_ + x);
    }
  };
  for (std::size_t i = 0; i < n; ++i) for_cells(i, [&](std::size_t c) { ++offsets_[c + 1]; });
  for (std::size_t c = 0; c + 1 < offsets_.size(); ++c) offsets_[c + 1] += offsets_[c];
  items_.resize(offsets_.back());
  std::vector<std::uint32_t> fill(offsets_.begin(), offsets_.end() - 1);
  for (std::size_t i = 0; i < n; ++i) {
    for_cells(i, [&](std::size_t c) { items_[fill[c]++] = static_cast<std::uint32_t>(i); });
  }
}

}  // namespace nbvscout::layout
