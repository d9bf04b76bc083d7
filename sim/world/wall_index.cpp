#include "sim/world/wall_index.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/line_crossing.hpp"

namespace nbvscout::world {

WallIndex::WallIndex(std::span<const Segment> segments, double cell_size)
    : segments_(segments.begin(), segments.end()),
      grid_(layout::SegmentGridOptions{.cell_size_m = cell_size, .padding_m = 0.0, .only_reached_cells = true}) {
  std::vector<core::Vec2> a;
  std::vector<core::Vec2> b;
  a.reserve(segments_.size());
  b.reserve(segments_.size());
  for (const Segment& s : segments_) {
    a.push_back(s.a);
    b.push_back(s.b);
  }
  grid_.build(a, b);
}

RayHit WallIndex::raycast(core::Vec2 origin, core::Vec2 direction, double max_range) const noexcept {
  RayHit best;
  if (segments_.empty() || !(max_range > 0.0)) return best;
  double best_t = std::numeric_limits<double>::infinity();
  grid_.walk_cells(origin, direction, max_range,
                   [&](std::span<const std::uint32_t> cell, double exit_t) {
                     for (const std::uint32_t i : cell) {
                       const Segment& s = segments_[i];
                       const auto c = core::line_crossing(origin, direction, s.a, s.b);
                       if (!c || c->t < 0.0 || c->t > max_range || c->s < 0.0 || c->s > 1.0 || c->t >= best_t) continue;
                       best_t = c->t;
                       best.segment = i;
                       best.cos_incidence = std::min(1.0, std::abs(c->den) / norm(s.b - s.a));
                     }
                     return best_t <= exit_t;
                   });
  if (best_t <= max_range) {
    best.hit = true;
    best.range = best_t;
  }
  return best;
}

bool WallIndex::touches(core::Vec2 a, core::Vec2 b, double radius) const noexcept {
  bool hit = false;
  grid_.for_each_cell_in_box({std::min(a.x, b.x) - radius, std::min(a.y, b.y) - radius},
                             {std::max(a.x, b.x) + radius, std::max(a.y, b.y) + radius},
                             [&](std::span<const std::uint32_t> cell) {
                               for (const std::uint32_t i : cell) {
                                 const Segment& s = segments_[i];
                                 if (segment_segment_distance(a, b, s.a, s.b) < radius) {
                                   hit = true;
                                   break;
                                 }
                               }
                               return hit;
                             });
  return hit;
}

}  // namespace nbvscout::world
