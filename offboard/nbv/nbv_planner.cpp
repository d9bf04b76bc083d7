#include "offboard/nbv/nbv_planner.hpp"

#include <algorithm>
#include <cmath>

namespace nbvscout::nbv {

NbvPlanner::NbvPlanner(const PlannerParams& params)
    : params_(params),
      rng_(params.candidates.seed),
      estimator_(params.sensing, params.candidates.rays, params.max_free_edge_m),
      graph_(params.path) {}

Plan NbvPlanner::plan(const layout::SafeRegion& region, layout::Vec2 position, std::span<const layout::Vec2> avoid) {
  Plan out;
  scored_.clear();
  if (region.termination(params_.max_free_edge_m).complete) {
    out.status = PlanStatus::kComplete;
    return out;
  }
  estimator_.build(region);
  graph_.build(region, position);
  candidates_.clear();
  const CandidateParams& c = params_.candidates;
  for (std::uint32_t k = 0; k < c.samples; ++k) {
    const std::optional<layout::Vec2> q = graph_.sample(rng_);
    if (!q) break;
    ++out.samples;
    const bool revisit = std::any_of(avoid.begin(), avoid.end(), [&](layout::Vec2 a) {
      return layout::norm(a - *q) < c.revisit_radius_m;
    });
    if (revisit) continue;
    const ViewEstimate v = estimator_.evaluate(*q);
    if (v.overlap_m > c.min_overlap_m && v.new_space_m > c.min_gain_m) candidates_.push_back({*q, v});
  }
  out.kept = candidates_.size();
  std::sort(candidates_.begin(), candidates_.end(),
            [](const Candidate& a, const Candidate& b) { return a.view.new_space_m > b.view.new_space_m; });
  const Candidate* best = nullptr;
  double best_length = 0.0;
  for (const Candidate& cand : candidates_) {
    if (best != nullptr && cand.view.new_space_m <= out.score) break;
    const double length = graph_.distance_to(cand.q);
    if (length == FreeSpaceGraph::kUnreachable) continue;
    const double goodness = cand.view.new_space_m * std::exp(-c.lambda_per_m * length);
    scored_.push_back({cand.q, cand.view.new_space_m, goodness});
    if (best == nullptr || goodness > out.score) {
      best = &cand;
      best_length = length;
      out.score = goodness;
    }
  }
  if (best == nullptr) return out;
  out.status = PlanStatus::kGoal;
  out.goal = best->q;
  out.gain_m = best->view.new_space_m;
  out.path_length_m = best_length;
  out.path = graph_.path_to(best->q);
  return out;
}

}  // namespace nbvscout::nbv
