#include "sim/explore_bench/wall_deviation.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace nbvscout::explore_bench {

double WallDeviation::distance_to_walls(core::Vec2 p) const {
  double best = std::numeric_limits<double>::infinity();
  for (const world::Segment& w : plan_.walls()) best = std::min(best, world::point_segment_distance(p, w.a, w.b));
  return best;
}

WallDeviationResult WallDeviation::measure(const layout::LayoutModel& model, double tolerance_m) const {
  WallDeviationResult r;
  const auto to_map = [&](const ClipperLib::IntPoint& q) {
    const core::Pose2 m = world::compose(start_, core::Pose2{static_cast<double>(q.X) * 1e-3,
                                                               static_cast<double>(q.Y) * 1e-3, 0.0});
    return core::Vec2{m.x, m.y};
  };
  for (const layout::LabelledRing& ring : model.region.rings) {
    for (std::size_t i = 0; i < ring.size(); ++i) {
      if (ring.labels[i] != layout::EdgeLabel::kSolid) continue;
      const core::Vec2 a = to_map(ring.path[i]);
      const core::Vec2 b = to_map(ring.next(i));
      const double len = core::norm(b - a);
      r.solid_length_m += len;
      const std::size_t n = std::max<std::size_t>(1, static_cast<std::size_t>(std::ceil(len / step_m_)));
      for (std::size_t k = 0; k <= n; ++k) {
        const core::Vec2 p = a + (static_cast<double>(k) / static_cast<double>(n)) * (b - a);
        const double d = distance_to_walls(p);
        ++r.samples;
        if (d > r.max_m) {
          r.max_m = d;
          r.worst = p;
        }
        if (d > tolerance_m && k < n) r.beyond_m += len / static_cast<double>(n);
      }
    }
  }
  return r;
}

}  // namespace nbvscout::explore_bench
