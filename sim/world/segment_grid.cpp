#include "sim/world/segment_grid.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace nbvscout::world {

SegmentGrid::SegmentGrid(std::span<const Segment> segments, double cell_size)
    : segments_(segments.begin(), segments.end()), cell_(cell_size > 0.0 ? cell_size : 1.0) {
  core::Vec2 lo{std::numeric_limits<double>::max(), std::numeric_limits<double>::max()};
  core::Vec2 hi{std::numeric_limits<double>::lowest(), std::numeric_limits<double>::lowest()};
  for (const Segment& s : segments_) {
    lo = {std::min({lo.x, s.a.x, s.b.x}), std::min({lo.y, s.a.y, s.b.y})};
    hi = {std::max({hi.x, s.a.x, s.b.x}), std::max({hi.y, s.a.y, s.b.y})};
  }
  if (segments_.empty()) {
    lo = {0.0, 0.0};
    hi = {0.0, 0.0};
  }
  constexpr double kMaxCells = 4194304.0;
  while (std::ceil((hi.x - lo.x) / cell_ + 1.0) * std::ceil((hi.y - lo.y) / cell_ + 1.0) > kMaxCells) cell_ *= 2.0;
  lo_ = lo;
  nx_ = static_cast<int>(std::floor((hi.x - lo.x) / cell_)) + 1;
  ny_ = static_cast<int>(std::floor((hi.y - lo.y) / cell_)) + 1;
  const std::size_t cells = static_cast<std::size_t>(nx_) * static_cast<std::size_t>(ny_);
  std::vector<std::uint32_t> counts(cells + 1, 0);
  const auto each_cell = [&](const Segment& s, auto&& visit) {
    const int x0 = column(std::min(s.a.x, s.b.x));
    const int x1 = column(std::max(s.a.x, s.b.x));
    const int y0 = row(std::min(s.a.y, s.b.y));
    const int y1 = row(std::max(s.a.y, s.b.y));
    for (int iy = y0; iy <= y1; ++iy) {
      for (int ix = x0; ix <= x1; ++ix) {
        // Skip cells of the box the segment does not reach (a cell is kept
        // when the segment passes within half a cell diagonal of its centre).
        const core::Vec2 centre{lo_.x + (ix + 0.5) * cell_, lo_.y + (iy + 0.5) * cell_};
        if (point_segment_distance(centre, s.a, s.b) > 0.7072 * cell_) continue;
        visit(static_cast<std::size_t>(iy) * static_cast<std::size_t>(nx_) + static_cast<std::size_t>(ix));
      }
    }
  };
  for (const Segment& s : segments_) each_cell(s, [&](std::size_t c) { ++counts[c + 1]; });
  for (std::size_t c = 0; c < cells; ++c) counts[c + 1] += counts[c];
  offsets_ = counts;
  items_.resize(offsets_.back());
  for (std::uint32_t i = 0; i < segments_.size(); ++i) {
    each_cell(segments_[i], [&](std::size_t c) { items_[counts[c]++] = i; });
  }
}

int SegmentGrid::column(double x) const noexcept {
  return std::clamp(static_cast<int>(std::floor((x - lo_.x) / cell_)), 0, nx_ - 1);
}

int SegmentGrid::row(double y) const noexcept {
  return std::clamp(static_cast<int>(std::floor((y - lo_.y) / cell_)), 0, ny_ - 1);
}

std::span<const std::uint32_t> SegmentGrid::cell(int ix, int iy) const noexcept {
  const std::size_t c = static_cast<std::size_t>(iy) * static_cast<std::size_t>(nx_) + static_cast<std::size_t>(ix);
  return std::span<const std::uint32_t>(items_).subspan(offsets_[c], offsets_[c + 1] - offsets_[c]);
}

RayHit SegmentGrid::raycast(core::Vec2 origin, core::Vec2 direction, double max_range) const noexcept {
  RayHit best;
  if (segments_.empty() || !(max_range > 0.0)) return best;
  // Clip the ray to the grid's box (slab method).
  const core::Vec2 hi{lo_.x + nx_ * cell_, lo_.y + ny_ * cell_};
  double t0 = 0.0;
  double t1 = max_range;
  const double o[2] = {origin.x, origin.y};
  const double d[2] = {direction.x, direction.y};
  const double lo[2] = {lo_.x, lo_.y};
  const double up[2] = {hi.x, hi.y};
  for (int k = 0; k < 2; ++k) {
    if (d[k] == 0.0) {
      if (o[k] < lo[k] || o[k] > up[k]) return best;
      continue;
    }
    double ta = (lo[k] - o[k]) / d[k];
    double tb = (up[k] - o[k]) / d[k];
    if (ta > tb) std::swap(ta, tb);
    t0 = std::max(t0, ta);
    t1 = std::min(t1, tb);
  }
  if (t0 > t1) return best;
  const core::Vec2 entry = origin + t0 * direction;
  int ix = column(entry.x);
  int iy = row(entry.y);
  const int step_x = direction.x > 0.0 ? 1 : -1;
  const int step_y = direction.y > 0.0 ? 1 : -1;
  constexpr double kInf = std::numeric_limits<double>::infinity();
  const double delta_x = direction.x != 0.0 ? cell_ / std::abs(direction.x) : kInf;
  const double delta_y = direction.y != 0.0 ? cell_ / std::abs(direction.y) : kInf;
  double next_x = direction.x != 0.0 ? (lo_.x + (ix + (step_x > 0 ? 1 : 0)) * cell_ - origin.x) / direction.x : kInf;
  double next_y = direction.y != 0.0 ? (lo_.y + (iy + (step_y > 0 ? 1 : 0)) * cell_ - origin.y) / direction.y : kInf;
  double best_t = kInf;
  while (true) {
    for (const std::uint32_t i : cell(ix, iy)) {
      const Segment& s = segments_[i];
      const core::Vec2 e = s.b - s.a;
      const double denom = cross(direction, e);
      if (denom == 0.0) continue;  // parallel: the neighbouring segments catch it
      const core::Vec2 w = s.a - origin;
      const double t = cross(w, e) / denom;
      const double u = cross(w, direction) / denom;
      if (t < 0.0 || t > max_range || u < 0.0 || u > 1.0 || t >= best_t) continue;
      best_t = t;
      best.segment = i;
      best.cos_incidence = std::min(1.0, std::abs(denom) / norm(e));
    }
    const double exit_t = std::min(next_x, next_y);
    if (best_t <= exit_t || exit_t > t1) break;
    if (next_x < next_y) {
      ix += step_x;
      next_x += delta_x;
      if (ix < 0 || ix >= nx_) break;
    } else {
      iy += step_y;
      next_y += delta_y;
      if (iy < 0 || iy >= ny_) break;
    }
  }
  if (best_t <= max_range) {
    best.hit = true;
    best.range = best_t;
  }
  return best;
}

bool SegmentGrid::touches(core::Vec2 a, core::Vec2 b, double radius) const noexcept {
  if (segments_.empty()) return false;
  const int x0 = column(std::min(a.x, b.x) - radius);
  const int x1 = column(std::max(a.x, b.x) + radius);
  const int y0 = row(std::min(a.y, b.y) - radius);
  const int y1 = row(std::max(a.y, b.y) + radius);
  for (int iy = y0; iy <= y1; ++iy) {
    for (int ix = x0; ix <= x1; ++ix) {
      for (const std::uint32_t i : cell(ix, iy)) {
        const Segment& s = segments_[i];
        if (segment_segment_distance(a, b, s.a, s.b) < radius) return true;
      }
    }
  }
  return false;
}

}  // namespace nbvscout::world
