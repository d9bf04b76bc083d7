#include "offboard/nbv/nbv_planner.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <optional>

#include "offboard/layout/millimetres.hpp"

namespace nbvscout::nbv {

NbvPlanner::NbvPlanner(const PlannerParams& params)
    : params_(params),
      rng_(params.candidates.seed),
      estimator_(params.sensing, params.candidates.rays, params.max_free_edge_m, params.candidates.overlap_range_m,
                 params.candidates.wall_gap_m),
      refined_(params.sensing, std::max<std::size_t>(params.candidates.refine_rays, 4), params.max_free_edge_m,
               params.candidates.overlap_range_m, params.candidates.wall_gap_m),
      graph_(params.path),
      closer_(params.sensing, CloserParams{.min_length_m = params.max_free_edge_m,
                                           .probe_step_m = std::max(0.05, 0.25 * params.max_free_edge_m),
                                           .direction_step_rad = 2.0 * std::numbers::pi / params.candidates.rays,
                                           .cell_m = 0.5 * params.path.clearance_m,
                                           .wall_behind_m = params.path.robot_radius_m + params.path.clearance_m}) {}

void NbvPlanner::walls(const layout::LayoutModel& model, std::vector<layout::ModelSegment>& out) {
  out.clear();
  for (const layout::MergedView& v : model.views) v.append_world_segments(out);
}

Plan NbvPlanner::plan(const layout::SafeRegion& region, core::Vec2 position, std::span<const core::Vec2> avoid,
                      std::span<const layout::ModelSegment> walls, std::span<const core::Vec2> visited) {
  Plan out;
  scored_.clear();
  if (region.termination(params_.max_free_edge_m).complete) {
    out.status = PlanStatus::kComplete;
    return out;
  }
  graph_.build(region, position, walls, visited);
  closer_.decide(region, graph_, walls);
  out.closed = closer_.closed_edges();
  if (closer_.open_count() == 0) {
    // Complete only if what is closed stays closed seen from everywhere the
    // robot has sensed from: a place it stood in, cut off from it now by a
    // passage F lost, is no proof that what that place sees is out of reach.
    // Planning goes on around such places (F may open the passage again);
    // the end it would make is no-candidate, not complete.
    if (!visited.empty()) {
      closer_.decide(region, graph_, walls, visited);
      if (closer_.open_count() > 0) return out;  // kNoCandidate
      out.closed = closer_.closed_edges();
    }
    out.status = PlanStatus::kComplete;
    return out;
  }
  estimator_.build(region, closer_.closed_flags(), walls);
  if (params_.candidates.refine_rays > 0 && params_.candidates.refine_top > 0) {
    refined_.build(region, closer_.closed_flags(), walls);
  }
  candidates_.clear();
  const CandidateParams& c = params_.candidates;
  // The open free edges longer than the termination threshold, by cumulative length.
  frontier_a_.clear();
  frontier_b_.clear();
  frontier_cum_.clear();
  double total = 0.0;
  const std::span<const std::uint8_t> closed = closer_.closed_flags();
  std::size_t flat = 0;
  for (const layout::LabelledRing& ring : region.rings) {
    for (std::size_t i = 0; i < ring.size(); ++i, ++flat) {
      if (ring.labels[i] != layout::EdgeLabel::kFree || closed[flat] != 0) continue;
      const core::Vec2 a = layout::to_m(ring.path[i]);
      const core::Vec2 b = layout::to_m(ring.next(i));
      const double len = core::norm(b - a);
      if (len <= params_.max_free_edge_m) continue;
      total += len;
      frontier_a_.push_back(a);
      frontier_b_.push_back(b);
      frontier_cum_.push_back(total);
    }
  }
  // Every other sample lies within R / 2 of a point drawn uniformly on those edges (up to 50 tries),
  // so that the places that still see unexplored space are drawn however large F has grown.
  const double near_m = 0.5 * params_.sensing.max_range_m;
  const auto near_frontier = [&]() -> std::optional<core::Vec2> {
    std::uniform_real_distribution<double> along(0.0, total);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    for (int t = 0; t < 50; ++t) {
      const double s = along(rng_);
      const std::size_t e = static_cast<std::size_t>(
          std::lower_bound(frontier_cum_.begin(), frontier_cum_.end(), s) - frontier_cum_.begin());
      const std::size_t i = std::min(e, frontier_cum_.size() - 1);
      const core::Vec2 p = frontier_a_[i] + unit(rng_) * (frontier_b_[i] - frontier_a_[i]);
      const double r = near_m * std::sqrt(unit(rng_));
      const core::Vec2 q = p + core::polar(r, 2.0 * std::numbers::pi * unit(rng_));
      if (graph_.goal_region_interior(q)) return q;
    }
    return std::nullopt;
  };
  std::size_t negligible = 0;  // samples past the overlap filter that see at most min_gain_m or add less than min_gain_m2
  std::size_t unlocalised = 0;  // samples that would add min_gain_m2 but see too little solid edge to align
  for (std::uint32_t k = 0; k < c.samples; ++k) {
    std::optional<core::Vec2> q;
    if (k % 2 == 1 && total > 0.0) q = near_frontier();
    if (!q) q = graph_.sample(rng_);
    if (!q) break;
    ++out.samples;
    const bool revisit = std::any_of(avoid.begin(), avoid.end(), [&](core::Vec2 a) {
      return core::norm(a - *q) < c.revisit_radius_m;
    });
    if (revisit) continue;
    const ViewEstimate v = estimator_.evaluate(*q);
    if (!(v.overlap_m > c.min_overlap_m)) {
      if (v.new_area_m2 >= c.min_gain_m2 && v.new_space_m > c.min_gain_m) ++unlocalised;
      continue;
    }
    // A view that can localise and sees at most min_gain_m of new space
    // adds as little as one under min_gain_m2: both are negligible.
    if (!(v.new_space_m > c.min_gain_m) || v.new_area_m2 < c.min_gain_m2) {
      ++negligible;
      continue;
    }
    candidates_.push_back({*q, v});
  }
  out.kept = candidates_.size();
  std::sort(candidates_.begin(), candidates_.end(),
            [](const Candidate& a, const Candidate& b) { return a.view.new_area_m2 > b.view.new_area_m2; });
  // The refine_top best by coarse goodness are estimated again with
  // refine_rays rays, and the best of those by refined goodness is chosen;
  // if none of them still adds min_gain_m2, they are dropped and the next
  // ones are taken. Without refinement, the best by coarse goodness.
  const bool refine = c.refine_rays > 0 && c.refine_top > 0;
  const std::size_t top = refine ? c.refine_top : 1;
  length_.assign(candidates_.size(), -1.0);  // -1: not computed yet
  dropped_.assign(candidates_.size(), 0);
  std::size_t dropped_for_gain = 0;
  const Candidate* best = nullptr;
  double best_length = 0.0;
  ViewEstimate best_view;
  while (best == nullptr) {
    top_.clear();
    for (std::size_t i = 0; i < candidates_.size(); ++i) {
      if (dropped_[i] != 0) continue;
      const Candidate& cand = candidates_[i];
      // exp(-lambda L) <= 1: an area no larger than the top's last goodness cannot enter it.
      if (top_.size() == top && cand.view.new_area_m2 <= top_.back().goodness) break;
      if (length_[i] < 0.0) {
        length_[i] = graph_.distance_to(cand.q);
        if (length_[i] != FreeSpaceGraph::kUnreachable) {
          scored_.push_back({cand.q, cand.view.new_area_m2, cand.view.new_area_m2 * std::exp(-c.lambda_per_m * length_[i])});
        }
      }
      if (length_[i] == FreeSpaceGraph::kUnreachable) {
        dropped_[i] = 1;
        continue;
      }
      const Ranked r{cand.view.new_area_m2 * std::exp(-c.lambda_per_m * length_[i]), i};
      top_.insert(std::upper_bound(top_.begin(), top_.end(), r,
                                   [](const Ranked& x, const Ranked& y) { return x.goodness > y.goodness; }),
                  r);
      if (top_.size() > top) top_.pop_back();
    }
    if (top_.empty()) break;
    for (const Ranked& r : top_) {
      const Candidate& cand = candidates_[r.index];
      ViewEstimate v = cand.view;
      if (refine) {
        v = refined_.evaluate(cand.q);
        if (!(v.new_area_m2 >= c.min_gain_m2 && v.new_space_m > c.min_gain_m)) {
          dropped_[r.index] = 1;
          ++dropped_for_gain;
          ++negligible;
          continue;
        }
      }
      const double goodness = v.new_area_m2 * std::exp(-c.lambda_per_m * length_[r.index]);
      if (best == nullptr || goodness > out.score) {
        best = &cand;
        best_length = length_[r.index];
        best_view = v;
        out.score = goodness;
      }
    }
  }
  if (best == nullptr) {
    // Views that localise exist, but none the robot can reach sees more than
    // min_gain_m or adds min_gain_m2: what is left open is not worth a view.
    // Complete, with every open edge closed for that reason. Not when some
    // place would add that much but could not be aligned there, nor from a
    // start that reaches nothing (the robot's estimate off F): that is
    // no-candidate. Every candidate left was dropped for its gain or because
    // no path reaches it. Those that would add more but lie where the robot
    // cannot go count only if their component of the goal region is reached
    // by neither the robot's paths nor a place it sensed from (space behind
    // a gap narrower than the robot): one in a component it stood in means a
    // passage F lost, which is no-candidate.
    const std::size_t unreachable = candidates_.size() - dropped_for_gain;
    if ((negligible > 0 || unreachable > 0) && unlocalised == 0 && graph_.start_usable()) {
      if (unreachable > 0) {
        closer_.decide(region, graph_, walls, visited);
        for (std::size_t i = 0; i < candidates_.size(); ++i) {
          if (length_[i] == FreeSpaceGraph::kUnreachable && closer_.reached(candidates_[i].q)) return out;
        }
        out.closed = closer_.closed_edges();
      }
      const std::span<const std::uint8_t> flags = closer_.closed_flags();
      std::size_t e = 0;
      for (const layout::LabelledRing& ring : region.rings) {
        for (std::size_t i = 0; i < ring.size(); ++i, ++e) {
          if (ring.labels[i] != layout::EdgeLabel::kFree || flags[e] != 0) continue;
          const core::Vec2 a = layout::to_m(ring.path[i]);
          const core::Vec2 b = layout::to_m(ring.next(i));
          if (core::norm(b - a) > params_.max_free_edge_m) out.closed.push_back({a, b, ClosedReason::kNegligibleGain, 0.0});
        }
      }
      out.status = PlanStatus::kComplete;
    }
    return out;
  }
  out.status = PlanStatus::kGoal;
  out.goal = best->q;
  out.gain_m = best_view.new_space_m;
  out.gain_m2 = best_view.new_area_m2;
  out.path_length_m = best_length;
  out.path = graph_.path_to(best->q);
  return out;
}

}  // namespace nbvscout::nbv
