#include "offboard/layout/segment_grid.hpp"

namespace nbvscout::layout {
namespace {

// Distance from p to the segment [a, b].
[[nodiscard]] double point_segment_distance(core::Vec2 p, core::Vec2 a, core::Vec2 b) noexcept {
  const core::Vec2 e = b - a;
  const double len2 = dot(e, e);
  const double t = len2 > 0.0 ? std::clamp(dot(p - a, e) / len2, 0.0, 1.0) : 0.0;
  return norm(p - (a + t * e));
}

}  // namespace

void SegmentGrid::build(std::span<const core::Vec2> a, std::span<const core::Vec2> b) {
  const std::size_t n = std::min(a.size(), b.size());
  items_.clear();
  seen_.assign(n, 0);
  stamp_ = 0;
  nx_ = ny_ = 1;
  offsets_.assign(2, 0);
  origin_ = {};
  cell_ = options_.cell_size_m > 0.0 ? options_.cell_size_m : 1.0;
  if (n == 0) return;
  core::Vec2 lo{std::numeric_limits<double>::max(), std::numeric_limits<double>::max()};
  core::Vec2 hi{-lo.x, -lo.y};
  for (std::size_t i = 0; i < n; ++i) {
    lo = {std::min({lo.x, a[i].x, b[i].x}), std::min({lo.y, a[i].y, b[i].y})};
    hi = {std::max({hi.x, a[i].x, b[i].x}), std::max({hi.y, a[i].y, b[i].y})};
  }
  origin_ = lo;
  const auto cells_for = [&](double c) {
    return (std::floor((hi.x - lo.x) / c) + 1.0) * (std::floor((hi.y - lo.y) / c) + 1.0);
  };
  while (cells_for(cell_) > static_cast<double>(kMaxCells)) cell_ *= 2.0;
  nx_ = static_cast<std::size_t>(std::floor((hi.x - lo.x) / cell_)) + 1;
  ny_ = static_cast<std::size_t>(std::floor((hi.y - lo.y) / cell_)) + 1;
  offsets_.assign(nx_ * ny_ + 1, 0);
  const double pad = options_.padding_m;
  // A cell is reached when the segment passes within half its diagonal (plus
  // the padding) of its centre; 0.7072 rounds sqrt(2) / 2 up.
  const double reach = 0.7072 * cell_ + pad;
  const auto for_cells = [&](std::size_t i, auto&& f) {
    const std::size_t x0 = column(std::min(a[i].x, b[i].x) - pad);
    const std::size_t x1 = column(std::max(a[i].x, b[i].x) + pad);
    const std::size_t y0 = row(std::min(a[i].y, b[i].y) - pad);
    const std::size_t y1 = row(std::max(a[i].y, b[i].y) + pad);
    for (std::size_t y = y0; y <= y1; ++y) {
      for (std::size_t x = x0; x <= x1; ++x) {
        if (options_.only_reached_cells) {
          const core::Vec2 centre{origin_.x + (static_cast<double>(x) + 0.5) * cell_,
                            origin_.y + (static_cast<double>(y) + 0.5) * cell_};
          if (point_segment_distance(centre, a[i], b[i]) > reach) continue;
        }
        f(y * nx_ + x);
      }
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

}  // namespace nbvscout::layout
