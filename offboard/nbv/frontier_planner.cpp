#include "offboard/nbv/frontier_planner.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include "offboard/layout/millimetres.hpp"

namespace nbvscout::nbv {

using core::Vec2;

namespace {

constexpr std::size_t kGoalTries = 3;  // points tried on either side of a frontier's midpoint

struct Frontier {
  std::vector<core::Vec2> points;  // the chain's vertices, in order
  double length_m = 0.0;
};

double point_segment(core::Vec2 p, core::Vec2 a, core::Vec2 b) {
  const core::Vec2 e = b - a;
  const double len2 = core::dot(e, e);
  const double t = len2 > 0.0 ? std::clamp(core::dot(p - a, e) / len2, 0.0, 1.0) : 0.0;
  return core::norm(p - (a + t * e));
}

void find_frontiers(const layout::SafeRegion& region, std::vector<Frontier>& out) {
  for (const layout::LabelledRing& ring : region.rings) {
    const std::size_t n = ring.size();
    std::size_t first = n;  // a solid edge to start the walk from
    for (std::size_t i = 0; i < n; ++i) {
      if (ring.labels[i] == layout::EdgeLabel::kSolid) {
        first = i;
        break;
      }
    }
    Frontier cur;
    const auto flush = [&] {
      if (cur.points.size() >= 2) out.push_back(cur);
      cur = {};
    };
    for (std::size_t k = 0; k < n; ++k) {
      const std::size_t i = first == n ? k : (first + 1 + k) % n;
      if (ring.labels[i] == layout::EdgeLabel::kFree) {
        const core::Vec2 a = layout::to_m(ring.path[i]);
        const core::Vec2 b = layout::to_m(ring.next(i));
        if (cur.points.empty()) cur.points.push_back(a);
        cur.points.push_back(b);
        cur.length_m += core::norm(b - a);
      } else {
        flush();
      }
    }
    flush();
  }
}

// The point at `along` metres from the chain's first vertex.
core::Vec2 point_at(const Frontier& f, double along) {
  double left = along;
  for (std::size_t i = 0; i + 1 < f.points.size(); ++i) {
    const core::Vec2 e = f.points[i + 1] - f.points[i];
    const double len = core::norm(e);
    if (left <= len && len > 0.0) return f.points[i] + (left / len) * e;
    left -= len;
  }
  return f.points.back();
}

}  // namespace

FrontierPlanner::FrontierPlanner(const PlannerParams& params, FrontierStrategy strategy)
    : params_(params), strategy_(strategy), graph_(params.path) {}

Plan FrontierPlanner::plan(const layout::SafeRegion& region, core::Vec2 position, std::span<const core::Vec2> visited) {
  Plan out;
  if (region.termination(params_.max_free_edge_m).complete) {
    out.status = PlanStatus::kComplete;
    return out;
  }
  graph_.build(region, position);
  std::vector<Frontier> frontiers;
  find_frontiers(region, frontiers);
  const FrontierParams& fp = params_.frontier;
  bool found = false;
  for (const Frontier& f : frontiers) {
    if (f.length_m <= fp.min_length_m) continue;
    ++out.samples;
    // The midpoint first, then points ever farther from it on either side.
    std::optional<core::Vec2> goal;
    double length = FreeSpaceGraph::kUnreachable;
    for (std::size_t k = 0; k < 2 * kGoalTries + 1 && !goal; ++k) {
      const double off = static_cast<double>((k + 1) / 2) * (k % 2 == 0 ? 1.0 : -1.0) * f.length_m /
                         static_cast<double>(2 * kGoalTries + 2);
      const std::optional<core::Vec2> g = graph_.nearest_goal(point_at(f, 0.5 * f.length_m + off));
      if (!g) break;
      const bool seen = std::any_of(visited.begin(), visited.end(), [&](core::Vec2 v) {
        return core::norm(v - *g) < fp.blacklist_radius_m;
      });
      if (seen) continue;
      length = graph_.distance_to(*g);
      if (length != FreeSpaceGraph::kUnreachable) goal = g;
    }
    if (!goal) continue;
    ++out.kept;
    double cost = length;
    if (strategy_ == FrontierStrategy::kExploreLite) {
      double d = FreeSpaceGraph::kUnreachable;
      for (std::size_t i = 0; i + 1 < f.points.size(); ++i) {
        d = std::min(d, point_segment(position, f.points[i], f.points[i + 1]));
      }
      cost = fp.potential_scale * d - fp.gain_scale * f.length_m;
    }
    if (!found || -cost > out.score) {
      found = true;
      out.score = -cost;
      out.goal = *goal;
      out.gain_m = f.length_m;
      out.path_length_m = length;
    }
  }
  if (!found) return out;
  out.status = PlanStatus::kGoal;
  out.path = graph_.path_to(out.goal);
  return out;
}

}  // namespace nbvscout::nbv
