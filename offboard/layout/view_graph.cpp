#include "offboard/layout/view_graph.hpp"

#include <algorithm>
#include <cmath>

#include "offboard/layout/pose_fusion.hpp"

namespace nbvscout::layout {

namespace {

// An information matrix of the world frame (x, y, theta) seen in the frame of
// a pose rotated by `theta`: the relative edge's residual is R^T dp there.
Eigen::Matrix3d to_frame(const Eigen::Matrix3d& world, double theta) {
  Eigen::Matrix3d a = Eigen::Matrix3d::Identity();
  a.topLeftCorner<2, 2>() = Eigen::Rotation2Dd(theta).toRotationMatrix();
  return a.transpose() * world * a;
}

AlignParams loop_params(const LayoutParams& p) {
  AlignParams a = p.align;
  a.translation_gate_m = std::max(a.translation_gate_m, p.graph.loop_window_m);
  a.samples = std::max(a.samples, p.graph.loop_samples);
  a.max_hypotheses = std::max<std::uint32_t>(a.max_hypotheses, 5 * a.samples);
  return a;
}

}  // namespace

ViewGraph::ViewGraph(const LayoutParams& params) : params_(params), loop_aligner_(loop_params(params)) {}

Eigen::Matrix3d ViewGraph::odometry_information(const core::Pose2& increment) const {
  const GraphParams& g = params_.graph;
  const double d = std::hypot(increment.x, increment.y);
  const double st = g.odometry_sigma_m + g.odometry_sigma_per_m * d;
  const double sr = g.odometry_sigma_rad + g.odometry_sigma_rad_per_rad * std::abs(core::wrap_angle(increment.theta)) +
                    g.odometry_sigma_rad_per_m * d;
  return Eigen::Vector3d(1.0 / (st * st), 1.0 / (st * st), 1.0 / (sr * sr)).asDiagonal();
}

std::uint32_t ViewGraph::add_node(const LocalModel& local, const core::Pose2& pose) {
  travel_.push_back(travel_.empty() ? 0.0 : travel_.back() + norm(pose.translation() - graph_.poses().back().translation()));
  locals_.push_back(local);
  return graph_.add_node(pose);
}

Eigen::Matrix3d ViewGraph::drift_covariance(double path_m) const {
  const GraphParams& g = params_.graph;
  const double st = g.loop_drift_sigma_m + g.loop_drift_sigma_per_m * path_m;
  const double sr = g.loop_drift_sigma_rad + g.loop_drift_sigma_rad_per_m * path_m;
  return Eigen::Vector3d(st * st, st * st, sr * sr).asDiagonal();
}

std::uint32_t ViewGraph::add_view(const LocalModel& local, const core::Pose2& pose,
                                  const std::optional<core::Pose2>& odometry, const AlignmentResult* alignment,
                                  std::vector<posegraph::Edge>& added) {
  const std::uint32_t node = add_node(local, pose);
  if (node == 0) return node;
  const std::uint32_t prev = node - 1;
  const core::Pose2& prev_pose = graph_.poses()[prev];
  if (odometry) {
    posegraph::Edge e{prev, node, *odometry, odometry_information(*odometry), posegraph::EdgeKind::kOdometry};
    if (graph_.add_edge(e)) added.push_back(e);
  }
  if (alignment != nullptr && alignment->reliable) {
    // One edge from each reference view whose lines the alignment matched
    // (its share of the information), or from the previous view with all of it.
    if (alignment->information_by_owner.empty()) {
      posegraph::Edge e{prev, node, prev_pose.between(pose), to_frame(alignment->information, prev_pose.theta),
                        posegraph::EdgeKind::kAlignment};
      if (graph_.add_edge(e)) added.push_back(e);
    }
    for (const auto& [owner, information] : alignment->information_by_owner) {
      if (owner >= node) continue;
      const core::Pose2& from = graph_.poses()[owner];
      posegraph::Edge e{owner, node, from.between(pose), to_frame(information, from.theta), posegraph::EdgeKind::kAlignment};
      if (graph_.add_edge(e)) added.push_back(e);
    }
  }
  return node;
}

std::uint32_t ViewGraph::replay_view(const LocalModel& local, const core::Pose2& pose,
                                     std::span<const posegraph::Edge> edges) {
  const std::uint32_t node = add_node(local, pose);
  for (const posegraph::Edge& e : edges) {
    if (graph_.add_edge(e) && e.kind == posegraph::EdgeKind::kLoop) {
      ++loops_;
      ++loops_since_;
    }
  }
  return node;
}

double ViewGraph::overlap_m(const MergedView& a, const MergedView& b) const {
  const double r = params_.sensing.max_range_m;
  const auto within = [r](const MergedView& v, const core::Vec2 centre) {
    double length = 0.0;
    for (const LocalSegment& s : v.segments) {
      const core::Vec2 pa = v.pose.apply(s.a);
      const core::Vec2 pb = v.pose.apply(s.b);
      if (norm(pa - centre) <= r && norm(pb - centre) <= r) length += norm(pb - pa);
    }
    return length;
  };
  return std::min(within(a, b.pose.translation()), within(b, a.pose.translation()));
}

std::size_t ViewGraph::close_loops(std::span<const MergedView> views, std::vector<posegraph::Edge>& added) {
  const GraphParams& g = params_.graph;
  const std::size_t n = graph_.nodes();
  if (n == 0 || views.size() != n) return 0;
  const std::uint32_t node = static_cast<std::uint32_t>(n - 1);
  const MergedView& latest = views[node];
  if (last_search_) {
    const core::Pose2 moved = last_search_->between(latest.pose);
    if (std::hypot(moved.x, moved.y) < g.loop_min_travel_m && std::abs(moved.theta) < g.loop_min_turn_rad) return 0;
  }
  last_search_ = latest.pose;
  const std::size_t recent = params_.align.recent_views;
  if (n <= recent + 1) return 0;
  candidates_.clear();
  for (std::uint32_t j = 0; j + recent < node; ++j) {
    if (norm(views[j].pose.translation() - latest.pose.translation()) > params_.sensing.max_range_m + g.loop_window_m) {
      continue;
    }
    const double overlap = overlap_m(views[j], latest);
    if (overlap >= g.loop_min_overlap_m) candidates_.emplace_back(overlap, j);
  }
  const std::size_t keep = std::min<std::size_t>(g.loop_candidates, candidates_.size());
  std::partial_sort(candidates_.begin(), candidates_.begin() + static_cast<std::ptrdiff_t>(keep), candidates_.end(),
                    [](const auto& a, const auto& b) { return a.first > b.first; });
  std::size_t found = 0;
  for (std::size_t c = 0; c < keep; ++c) {
    const std::uint32_t j = candidates_[c].second;
    const MergedView& v = views[j];
    reference_.clear();
    v.append_world_segments(reference_);
    loop_aligner_.set_model(reference_);
    const AlignmentResult a = loop_aligner_.align(locals_[node], latest.pose);
    if (!a.reliable || a.quality < g.loop_min_quality) continue;
    // The loop must agree with where the graph has the view, to within the
    // drift the path between the two views may have built up.
    const Eigen::Matrix3d drift = drift_covariance(travel_[node] - travel_[j]);
    if (!(PoseFusion::fuse(latest.pose, drift, a.pose, a.information).chi2 <= g.loop_gate_chi2)) {
      ++loops_gated_;
      continue;
    }
    posegraph::Edge e{j, node, v.pose.between(a.pose), to_frame(a.information, v.pose.theta), posegraph::EdgeKind::kLoop};
    if (!graph_.add_edge(e)) continue;
    added.push_back(e);
    ++found;
  }
  loops_ += found;
  loops_since_ += found;
  return found;
}

posegraph::OptimiseReport ViewGraph::optimise() {
  posegraph::OptimiseParams p;
  p.max_iterations = params_.graph.max_iterations;
  p.robust_scale = params_.graph.robust_scale;
  loops_since_ = 0;
  return graph_.optimise(p);
}

}  // namespace nbvscout::layout
