#include "offboard/nbv/view_estimator.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "core/line_crossing.hpp"
#include "offboard/layout/millimetres.hpp"

namespace nbvscout::nbv {

using core::Vec2;

ViewEstimator::ViewEstimator(const PlannerSensing& sensing, std::size_t rays, double min_gap_m, double overlap_range_m,
                             double wall_gap_m)
    : sensing_(sensing),
      rays_(rays),
      min_gap_m_(min_gap_m),
      overlap_range_m_(std::max(sensing.max_range_m, overlap_range_m)),
      wall_gap_m_(wall_gap_m),
      cos_eta_(std::cos(sensing.max_incidence_rad)) {}

void ViewEstimator::build(const layout::SafeRegion& region, std::span<const std::uint8_t> closed,
                          std::span<const layout::ModelSegment> walls) {
  wall_a_.clear();
  wall_b_.clear();
  for (const layout::ModelSegment& w : walls) {
    const double len = core::norm(w.b - w.a);
    if (!(len > 0.0)) continue;
    const core::Vec2 grow = (0.5 * wall_gap_m_ / len) * (w.b - w.a);
    wall_a_.push_back(w.a - grow);
    wall_b_.push_back(w.b + grow);
  }
  wall_grid_.build(wall_a_, wall_b_);
  a_.clear();
  b_.clear();
  solid_.clear();
  opaque_.clear();
  for (const layout::LabelledRing& ring : region.rings) {
    for (std::size_t i = 0; i < ring.size(); ++i) {
      a_.push_back(layout::to_m(ring.path[i]));
      b_.push_back(layout::to_m(ring.next(i)));
      solid_.push_back(ring.labels[i] == layout::EdgeLabel::kSolid);
      // A free edge no longer than min_gap_m is what the termination test
      // leaves open: no gain is counted behind it.
      opaque_.push_back(solid_.back() || (a_.size() <= closed.size() && closed[a_.size() - 1] != 0) ||
                        core::norm(b_.back() - a_.back()) <= min_gap_m_);
    }
  }
  grid_.build(a_, b_);
}

ViewEstimator::WallHit ViewEstimator::first_wall(core::Vec2 q, core::Vec2 d, double dtheta) {
  double best = INFINITY;
  std::size_t hit = 0;
  wall_grid_.walk(
      q, q + overlap_range_m_ * d,
      [&](std::size_t i) {
        const auto c = core::line_crossing(q, d, wall_a_[i], wall_b_[i]);
        if (c && c->t > 0.0 && c->t <= overlap_range_m_ && c->s >= 0.0 && c->s <= 1.0 && c->t < best) {
          best = c->t;
          hit = i;
        }
      },
      [&](double t_exit) { return best <= t_exit * overlap_range_m_; });
  if (!(best < INFINITY) || best < sensing_.min_range_m) return {best, 0.0};
  const core::Vec2 e = wall_b_[hit] - wall_a_[hit];
  const double len = core::norm(e);
  const bool front = core::cross(e, q - wall_a_[hit]) > 0.0;
  const double cos_inc = len > 0.0 ? std::abs(core::cross(e, d)) / len : 0.0;
  return {best, front && cos_inc >= cos_eta_ && cos_inc > 0.0 ? best * dtheta / cos_inc : 0.0};
}

ViewEstimate ViewEstimator::evaluate(core::Vec2 q) {
  ViewEstimate out;
  const double r_min = sensing_.min_range_m;
  const double r_max = sensing_.max_range_m;
  const double dtheta = 2.0 * std::numbers::pi / static_cast<double>(rays_);
  for (std::size_t k = 0; k < rays_; ++k) {
    const core::Vec2 d = core::polar(1.0, dtheta * static_cast<double>(k));
    const bool walls = !wall_a_.empty();
    // The ray ends at R, or at the first wall the views fitted if nearer.
    double r_end = r_max;
    if (walls) {
      const WallHit w = first_wall(q, d, dtheta);
      out.overlap_m += w.overlap_m;
      r_end = std::min(r_end, w.t);
      if (r_end <= r_min) continue;  // a wall within r: this ray sees nothing new
    }
    const core::Vec2 end = q + r_end * d;
    crossings_.clear();
    double first_opaque = INFINITY;
    grid_.walk(
        q, end,
        [&](std::size_t i) {
          const auto c = core::line_crossing(q, d, a_[i], b_[i]);
          if (c && c->t > 0.0 && c->t <= r_end && c->s >= 0.0 && c->s < 1.0) {
            crossings_.push_back({c->t, i});
            if (opaque_[i]) first_opaque = std::min(first_opaque, c->t);
          }
        },
        [&](double t_exit) { return first_opaque <= t_exit * r_end; });
    std::sort(crossings_.begin(), crossings_.end(), [](const Crossing& x, const Crossing& y) { return x.t < y.t; });
    // The part [t0, t1] of the ray outside F: its length, and its sector's area.
    const auto add = [&](double t0, double t1) {
      if (t1 <= t0) return;
      out.new_space_m += t1 - t0;
      out.new_area_m2 += 0.5 * dtheta * (t1 * t1 - t0 * t0);
    };
    // q lies in F: every crossing toggles inside/outside; stop at the first solid edge.
    bool inside = true;
    double last = 0.0;
    bool blocked = false;
    for (const Crossing& c : crossings_) {
      if (!inside) add(std::max(last, r_min), c.t);
      last = c.t;
      if (opaque_[c.edge]) {
        blocked = true;
        if (!solid_[c.edge]) break;
        const core::Vec2 e = b_[c.edge] - a_[c.edge];
        const double len = core::norm(e);
        const bool front = core::cross(e, q - a_[c.edge]) > 0.0;
        const double cos_inc = len > 0.0 ? std::abs(core::cross(e, d)) / len : 0.0;
        if (!walls && front && c.t >= r_min && cos_inc >= cos_eta_ && cos_inc > 0.0) {
          out.overlap_m += c.t * dtheta / cos_inc;
        }
        break;
      }
      inside = !inside;
    }
    if (!blocked && !inside) add(std::max(last, r_min), r_end);
  }
  return out;
}

}  // namespace nbvscout::nbv
