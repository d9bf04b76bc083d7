#include "offboard/nbv/free_edge_closer.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "core/line_crossing.hpp"
#include "offboard/layout/millimetres.hpp"
#include "offboard/nbv/grid_options.hpp"

namespace nbvscout::nbv {

FreeEdgeCloser::FreeEdgeCloser(const PlannerSensing& sensing, const CloserParams& params)
    : sensing_(sensing),
      params_(params),
      cos_eta_(std::cos(sensing.max_incidence_rad)),
      grid_(kGridOptions),
      wall_grid_(kGridOptions) {
  const double step = params_.direction_step_rad > 0.0 ? params_.direction_step_rad : 0.1;
  directions_.push_back(0.0);
  for (double phi = step; phi < 0.5 * std::numbers::pi; phi += step) {
    directions_.push_back(phi);
    directions_.push_back(-phi);
  }
}

void FreeEdgeCloser::decide(const layout::SafeRegion& region, FreeSpaceGraph& graph,
                            std::span<const layout::ModelSegment> walls, std::span<const core::Vec2> visited) {
  a_.clear();
  b_.clear();
  closed_.clear();
  closed_edges_.clear();
  open_ = 0;
  std::vector<std::size_t> long_free;
  for (const layout::LabelledRing& ring : region.rings) {
    for (std::size_t i = 0; i < ring.size(); ++i) {
      a_.push_back(layout::to_m(ring.path[i]));
      b_.push_back(layout::to_m(ring.next(i)));
      closed_.push_back(0);
      if (ring.labels[i] == layout::EdgeLabel::kFree && core::norm(b_.back() - a_.back()) > params_.min_length_m) {
        long_free.push_back(a_.size() - 1);
      }
    }
  }
  if (long_free.empty()) return;
  wall_a_.clear();
  wall_b_.clear();
  if (params_.wall_behind_m > 0.0) {
    for (const layout::ModelSegment& w : walls) {
      wall_a_.push_back(w.a);
      wall_b_.push_back(w.b);
    }
    if (!wall_a_.empty()) wall_grid_.build(wall_a_, wall_b_);
  }
  if (!wall_a_.empty()) {
    // Each maximal chain of consecutive free edges, all of whose edges (the
    // short ones too) have a wall behind them, is a sliver between solid
    // edges: its long edges close.
    std::size_t base = 0;
    for (const layout::LabelledRing& ring : region.rings) {
      const std::size_t n = ring.size();
      // From a solid edge, so that no chain wraps past the start; a ring with
      // none is one chain ((n + k) % n is k).
      std::size_t first = 0;
      while (first < n && ring.labels[first] == layout::EdgeLabel::kFree) ++first;
      const auto at = [&](std::size_t k) { return (first + k) % n; };
      for (std::size_t k = 0; k < n;) {
        if (ring.labels[at(k)] != layout::EdgeLabel::kFree) {
          ++k;
          continue;
        }
        std::size_t len = 0;
        while (k + len < n && ring.labels[at(k + len)] == layout::EdgeLabel::kFree) ++len;
        bool sliver = true;
        for (std::size_t m = 0; m < len && sliver; ++m) sliver = wall_behind(base + at(k + m));
        for (std::size_t m = 0; m < len && sliver; ++m) {
          const std::size_t e = base + at(k + m);
          if (core::norm(b_[e] - a_[e]) <= params_.min_length_m) continue;
          closed_[e] = 1;
          closed_edges_.push_back(ClosedEdge{a_[e], b_[e], ClosedReason::kWallBehind, 0.0});
        }
        k += len;
      }
      base += n;
    }
    std::erase_if(long_free, [&](std::size_t i) { return closed_[i] != 0; });
  }
  if (long_free.empty()) return;
  // From a start that reaches nothing, every edge would look out of reach:
  // that says the robot's estimate is off F, not that F is done.
  if (!graph.start_usable()) {
    open_ += long_free.size();
    return;
  }
  grid_.build(a_, b_);
  raster_.build(graph.goal_region(), params_.cell_m);
  component_reached_.assign(raster_.components() + 1, -1);
  component_misses_.assign(raster_.components() + 1, 0);
  // A component that holds a node the robot's paths reach is reached.
  for (std::size_t n = 0; n < graph.node_count(); ++n) {
    if (!graph.reached(n)) continue;
    const std::uint32_t c = raster_.component(graph.node(n));
    if (c != 0) component_reached_[c] = 1;
  }
  // So is one the robot has sensed from.
  for (const core::Vec2 p : visited) {
    const std::uint32_t c = raster_.component(p);
    if (c != 0) component_reached_[c] = 1;
  }
  for (const std::size_t i : long_free) {
    const double best = best_view(i, graph);
    if (best >= cos_eta_) {
      ++open_;
      continue;
    }
    closed_[i] = 1;
    ClosedEdge c;
    c.a = a_[i];
    c.b = b_[i];
    c.reason = best > 0.0 ? ClosedReason::kGrazing : ClosedReason::kOutOfReach;
    c.best_incidence_rad = best > 0.0 ? std::acos(std::min(1.0, best)) : 0.5 * std::numbers::pi;
    closed_edges_.push_back(c);
  }
}

bool FreeEdgeCloser::wall_behind(std::size_t i) {
  if (wall_a_.empty()) return false;
  const core::Vec2 a = a_[i];
  const core::Vec2 e = b_[i] - a;
  const double length = core::norm(e);
  const core::Vec2 d = (1.0 / length) * e;
  const core::Vec2 out{d.y, -d.x};  // away from F (free space lies on e's left)
  const double depth = params_.wall_behind_m;
  const double tolerance = 0.25 * depth;  // a wall fitted just inside F's boundary still stands behind it
  const double reach = depth + tolerance;
  const std::size_t probes = std::max<std::size_t>(1, static_cast<std::size_t>(std::ceil(length / params_.probe_step_m)));
  for (std::size_t k = 0; k < probes; ++k) {
    const core::Vec2 p = a + ((static_cast<double>(k) + 0.5) / static_cast<double>(probes)) * e;
    const core::Vec2 from = p - tolerance * out;
    bool hit = false;
    wall_grid_.walk(
        from, from + reach * out,
        [&](std::size_t j) {
          if (core::dot(wall_b_[j] - wall_a_[j], d) <= 0.0) return;  // the wall's back: not the surface that bounds F here
          const auto c = core::line_crossing(from, out, wall_a_[j], wall_b_[j]);
          if (c && c->t >= 0.0 && c->t <= reach && c->s >= 0.0 && c->s <= 1.0) hit = true;
        },
        [&](double) { return hit; });
    if (!hit) return false;
  }
  return true;
}

double FreeEdgeCloser::best_view(std::size_t i, FreeSpaceGraph& graph) {
  const core::Vec2 a = a_[i];
  const core::Vec2 e = b_[i] - a;
  const double length = core::norm(e);
  const core::Vec2 d = (1.0 / length) * e;
  const core::Vec2 normal{-d.y, d.x};  // into F
  const double r_min = sensing_.min_range_m;
  const double r_max = sensing_.max_range_m;
  const double h = raster_.cell_m();
  const std::size_t probes = std::max<std::size_t>(1, static_cast<std::size_t>(std::ceil(length / params_.probe_step_m)));
  double best = -1.0;
  for (const double phi : directions_) {
    const double cos_inc = std::cos(phi);
    if (cos_inc <= best) break;  // directions come most head-on first
    const core::Vec2 u{normal.x * std::cos(phi) - normal.y * std::sin(phi),
                       normal.x * std::sin(phi) + normal.y * std::cos(phi)};
    for (std::size_t k = 0; k < probes; ++k) {
      const core::Vec2 p = a + ((static_cast<double>(k) + 0.5) / static_cast<double>(probes)) * e;
      // The sight line from p into F ends at the first other edge of F it meets.
      double t_hit = r_max;
      const core::Vec2 end = p + r_max * u;
      grid_.walk(
          p, end,
          [&](std::size_t j) {
            if (j == i) return;
            const auto c = core::line_crossing(p, u, a_[j], b_[j]);
            if (c && c->t > 1e-9 && c->t < t_hit && c->s >= 0.0 && c->s <= 1.0) t_hit = c->t;
          },
          [&](double t_exit) { return t_hit <= t_exit * r_max; });
      for (double t = std::max(r_min, h); t < t_hit; t += h) {
        const core::Vec2 q = p + t * u;
        const std::uint32_t c = raster_.component(q);
        if (c == 0) continue;
        if (component_reached_[c] < 0) {
          if (!graph.goal_region_interior(q)) continue;  // a cell at the region's rim: ask at a point inside
          if (graph.distance_to(q) != FreeSpaceGraph::kUnreachable) {
            component_reached_[c] = 1;
          } else if (++component_misses_[c] == kMissesToDecide) {
            component_reached_[c] = 0;
          } else {
            continue;
          }
        }
        if (component_reached_[c] == 1) {
          best = cos_inc;
          break;
        }
      }
      if (best >= cos_inc) break;
    }
    if (best >= cos_eta_) return best;
  }
  return best;
}

bool FreeEdgeCloser::reached(core::Vec2 q) const noexcept {
  if (component_reached_.empty()) return false;
  const std::uint32_t c = raster_.component(q);
  return c != 0 && c < component_reached_.size() && component_reached_[c] == 1;
}

}  // namespace nbvscout::nbv
