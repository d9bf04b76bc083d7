#include "offboard/nbv/region_raster.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "offboard/layout/millimetres.hpp"

namespace nbvscout::nbv {

void RegionRaster::build(const ClipperLib::Paths& region_mm, double cell_m) {
  cells_.clear();
  nx_ = 0;
  ny_ = 0;
  components_ = 0;
  sizes_.assign(1, 0);
  cell_ = cell_m > 0.0 ? cell_m : 1.0;
  double lo_x = std::numeric_limits<double>::infinity();
  double lo_y = lo_x;
  double hi_x = -lo_x;
  double hi_y = -lo_x;
  for (const ClipperLib::Path& path : region_mm) {
    for (const ClipperLib::IntPoint& p : path) {
      const core::Vec2 m = layout::to_m(p);
      lo_x = std::min(lo_x, m.x);
      lo_y = std::min(lo_y, m.y);
      hi_x = std::max(hi_x, m.x);
      hi_y = std::max(hi_y, m.y);
    }
  }
  if (!(hi_x > lo_x) || !(hi_y > lo_y)) return;
  while (std::ceil((hi_x - lo_x) / cell_) * std::ceil((hi_y - lo_y) / cell_) > static_cast<double>(kMaxCells)) {
    cell_ *= 2.0;
  }
  origin_ = {lo_x, lo_y};
  nx_ = static_cast<std::size_t>(std::ceil((hi_x - lo_x) / cell_)) + 1;
  ny_ = static_cast<std::size_t>(std::ceil((hi_y - lo_y) / cell_)) + 1;
  cells_.assign(nx_ * ny_, 0);
  constexpr std::uint32_t kInside = std::numeric_limits<std::uint32_t>::max();
  // Scanline fill at the cell centres (even-odd).
  for (std::size_t y = 0; y < ny_; ++y) {
    const double cy = origin_.y + (static_cast<double>(y) + 0.5) * cell_;
    row_crossings_.clear();
    for (const ClipperLib::Path& path : region_mm) {
      const std::size_t n = path.size();
      for (std::size_t i = 0; i < n; ++i) {
        const core::Vec2 a = layout::to_m(path[i]);
        const core::Vec2 b = layout::to_m(path[(i + 1) % n]);
        if ((a.y <= cy) == (b.y <= cy)) continue;
        row_crossings_.push_back(a.x + (cy - a.y) / (b.y - a.y) * (b.x - a.x));
      }
    }
    std::sort(row_crossings_.begin(), row_crossings_.end());
    for (std::size_t k = 0; k + 1 < row_crossings_.size(); k += 2) {
      const double x0 = (row_crossings_[k] - origin_.x) / cell_ - 0.5;
      const double x1 = (row_crossings_[k + 1] - origin_.x) / cell_ - 0.5;
      const auto first = static_cast<std::size_t>(std::max(0.0, std::ceil(x0)));
      const double last = std::min(static_cast<double>(nx_ - 1), std::floor(x1));
      for (std::size_t x = first; static_cast<double>(x) <= last; ++x) cells_[y * nx_ + x] = kInside;
    }
  }
  // Label the 4-connected components.
  for (std::size_t seed = 0; seed < cells_.size(); ++seed) {
    if (cells_[seed] != kInside) continue;
    const std::uint32_t label = ++components_;
    std::size_t size = 0;
    stack_.clear();
    stack_.push_back(seed);
    cells_[seed] = label;
    while (!stack_.empty()) {
      const std::size_t c = stack_.back();
      stack_.pop_back();
      ++size;
      const std::size_t x = c % nx_;
      const std::size_t y = c / nx_;
      const auto visit = [&](std::size_t n) {
        if (cells_[n] == kInside) {
          cells_[n] = label;
          stack_.push_back(n);
        }
      };
      if (x > 0) visit(c - 1);
      if (x + 1 < nx_) visit(c + 1);
      if (y > 0) visit(c - nx_);
      if (y + 1 < ny_) visit(c + nx_);
    }
    sizes_.push_back(size);
  }
}

bool RegionRaster::cell_of(core::Vec2 q, std::size_t& x, std::size_t& y) const noexcept {
  if (nx_ == 0) return false;
  const double fx = std::floor((q.x - origin_.x) / cell_);
  const double fy = std::floor((q.y - origin_.y) / cell_);
  if (!(fx >= 0.0) || !(fy >= 0.0) || fx >= static_cast<double>(nx_) || fy >= static_cast<double>(ny_)) return false;
  x = static_cast<std::size_t>(fx);
  y = static_cast<std::size_t>(fy);
  return true;
}

std::uint32_t RegionRaster::component(core::Vec2 q) const noexcept {
  std::size_t x = 0;
  std::size_t y = 0;
  return cell_of(q, x, y) ? cells_[y * nx_ + x] : 0;
}

std::size_t RegionRaster::cells_in(std::uint32_t component) const noexcept {
  return component < sizes_.size() ? sizes_[component] : 0;
}

}  // namespace nbvscout::nbv
