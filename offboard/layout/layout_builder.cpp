#include "offboard/layout/layout_builder.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "offboard/layout/world_ring.hpp"

namespace nbvscout::layout {

namespace {

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

bool finite(const core::Pose2& p) { return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.theta); }

}  // namespace

LayoutBuilder::LayoutBuilder(const LayoutParams& params)
    : params_(params),
      aligner_(params.align),
      merger_(params.merge),
      transients_(params.merge),
      model_{SafeRegion{}, {}, SmallObjectMap(params.merge.small_object_merge_radius_m), {}, {}},
      graph_(params) {}

void LayoutBuilder::select_reference(const core::Pose2& prior) {
  const std::vector<MergedView>& views = model_.views;
  const std::size_t n = views.size();
  const std::size_t recent = std::min<std::size_t>(params_.align.recent_views, n);
  nearest_.clear();
  for (std::size_t i = 0; i + recent < n; ++i) {
    nearest_.emplace_back(norm(views[i].pose.translation() - prior.translation()), i);
  }
  const std::size_t nearby = std::min<std::size_t>(params_.align.nearby_views, nearest_.size());
  std::partial_sort(nearest_.begin(), nearest_.begin() + static_cast<std::ptrdiff_t>(nearby), nearest_.end());
  nearest_.resize(nearby);
  for (std::size_t i = n - recent; i < n; ++i) nearest_.emplace_back(0.0, i);
  reference_.clear();
  reference_owner_.clear();
  for (const auto& [distance, i] : nearest_) {
    views[i].append_world_segments(reference_);
    reference_owner_.resize(reference_.size(), static_cast<std::uint32_t>(i));
  }
  aligner_.set_model(reference_, reference_owner_);
}

StepReport LayoutBuilder::add(const LocalModel& local, const core::Pose2& odometry) {
  const core::Pose2 prior = started_ ? estimate_.compose(odometry_.between(odometry)) : odometry;
  odometry_ = odometry;
  return add_at(local, prior, started_);
}

StepReport LayoutBuilder::add_at(const LocalModel& local, const core::Pose2& prior, bool align,
                                  double translation_sigma_m) {
  return step(local, prior, align, nullptr, translation_sigma_m);
}

AlignmentResult LayoutBuilder::align_only(const LocalModel& local, const core::Pose2& prior) {
  AlignmentResult a;
  a.pose = prior;
  if (!started_ || model_.views.empty() || local.empty()) {
    a.reason = "nothing to align with";
    return a;
  }
  if (!finite(prior)) {
    a.reason = "the prior pose is not finite";
    return a;
  }
  select_reference(prior);
  return aligner_.align(local, prior);
}

void LayoutBuilder::move_estimate(const core::Pose2& prior, const core::Pose2& pose) {
  if (since_node_) since_node_ = since_node_->compose(estimate_.between(prior));
  estimate_ = pose;
}

StepReport LayoutBuilder::replay_at(const LocalModel& local, const core::Pose2& estimate,
                                    std::span<const posegraph::Edge> edges) {
  return step(local, estimate, false, &edges);
}

StepReport LayoutBuilder::step(const LocalModel& local, const core::Pose2& prior, bool align,
                               const std::span<const posegraph::Edge>* journaled, double translation_sigma_m) {
  StepReport report;
  report.step = step_++;
  report.prior = prior;
  report.alignment.pose = prior;
  const std::int64_t last_node = static_cast<std::int64_t>(model_.views.size()) - 1;
  if (!finite(prior)) {
    report.alignment.pose = estimate_;
    report.alignment.reason = "the prior pose is not finite";
    model_.path.push_back(SensingPosition{estimate_, local.stamp_s, false, false});
    path_links_.push_back(PathLink{last_node, false});
    since_node_.reset();
    return report;
  }
  if (started_ && since_node_) since_node_ = since_node_->compose(estimate_.between(prior));
  started_ = true;
  if (align && !model_.views.empty()) {
    const auto t0 = std::chrono::steady_clock::now();
    select_reference(prior);
    report.alignment = aligner_.align(local, prior, translation_sigma_m);
    report.align_s = seconds_since(t0);
    report.aligned = true;
  } else {
    report.alignment.reliable = true;  // nothing to align with: merged at the prior
  }
  estimate_ = report.alignment.pose;
  const bool merge = (report.alignment.reliable || params_.align.merge_unreliable) && !local.empty();
  if (merge) {
    const auto t0 = std::chrono::steady_clock::now();
    const LabelledRing f = to_world_ring(local, estimate_);
    const std::size_t before = model_.transients.size();
    transients_.detect(model_.region, f, report.step, model_.transients);
    report.transients_found = model_.transients.size() - before;
    report.merge = merger_.merge(model_.region, f);
    for (const SmallObject& o : local.small_objects) {
      model_.small_objects.add(SmallObject{estimate_.apply(o.centre), o.radius_m, 1});
    }
    report.small_objects_seen = local.small_objects.size();
    MergedView view{report.step, estimate_, {}};
    for (const LocalSegment& seg : local.segments) {
      if (!seg.small_object) view.segments.push_back(seg);
    }
    model_.views.push_back(std::move(view));
    report.merge_s = seconds_since(t0);
    report.merged = true;
    if (params_.graph.enabled) {
      if (journaled != nullptr) {
        report.node = graph_.replay_view(local, estimate_, *journaled);
        report.edges.assign(journaled->begin(), journaled->end());
      } else {
        const AlignmentResult* a = report.aligned && report.alignment.reliable ? &report.alignment : nullptr;
        const std::optional<core::Pose2> odometry = model_.views.size() > 1 ? since_node_ : std::nullopt;
        report.node = graph_.add_view(local, estimate_, odometry, a, report.edges);
        const auto t1 = std::chrono::steady_clock::now();
        report.loops = graph_.close_loops(model_.views, report.edges);
        report.loop_s = seconds_since(t1);
      }
    }
    since_node_ = core::Pose2{};
  }
  model_.path.push_back(SensingPosition{estimate_, local.stamp_s, report.merged, report.alignment.reliable});
  path_links_.push_back(PathLink{static_cast<std::int64_t>(model_.views.size()) - 1, report.merged});
  return report;
}

GraphReport LayoutBuilder::move_to_graph() {
  GraphReport r;
  const std::span<const core::Pose2> poses = graph_.poses();
  r.nodes = poses.size();
  r.edges = graph_.edges().size();
  r.loops = graph_.loop_edges();
  std::vector<core::Pose2> correction(poses.size());
  double sum = 0.0;
  for (std::size_t i = 0; i < poses.size(); ++i) {
    MergedView& v = model_.views[i];
    correction[i] = poses[i].compose(v.pose.inverse());
    const double shift = norm(poses[i].translation() - v.pose.translation());
    r.max_shift_m = std::max(r.max_shift_m, shift);
    sum += shift;
    v.pose = poses[i];
  }
  r.mean_shift_m = poses.empty() ? 0.0 : sum / static_cast<double>(poses.size());
  for (std::size_t i = 0; i < model_.path.size(); ++i) {
    const PathLink& link = path_links_[i];
    if (link.node < 0) continue;
    const std::size_t node = static_cast<std::size_t>(link.node);
    SensingPosition& p = model_.path[i];
    p.pose = link.is_node ? poses[node] : correction[node].compose(p.pose);
  }
  if (!path_links_.empty() && path_links_.back().node >= 0) estimate_ = model_.path.back().pose;
  return r;
}

void LayoutBuilder::remerge() {
  model_.region = SafeRegion{};
  model_.transients.clear();
  model_.small_objects = SmallObjectMap(params_.merge.small_object_merge_radius_m);
  for (std::uint32_t i = 0; i < graph_.nodes(); ++i) {
    const LocalModel& local = graph_.local(i);
    const MergedView& v = model_.views[i];
    const LabelledRing f = to_world_ring(local, v.pose);
    transients_.detect(model_.region, f, v.step, model_.transients);
    static_cast<void>(merger_.merge(model_.region, f));
    for (const SmallObject& o : local.small_objects) {
      model_.small_objects.add(SmallObject{v.pose.apply(o.centre), o.radius_m, 1});
    }
  }
}

GraphReport LayoutBuilder::optimise(bool remerge_region) {
  if (!params_.graph.enabled || graph_.nodes() < 2) return GraphReport{};
  const posegraph::OptimiseReport solve = graph_.optimise();
  GraphReport r;
  if (solve.ok) r = move_to_graph();
  r.solve = solve;
  if (solve.ok && remerge_region) {
    const auto t0 = std::chrono::steady_clock::now();
    remerge();
    r.remerge_s = seconds_since(t0);
    r.remerged = true;
  }
  return r;
}

bool LayoutBuilder::apply_poses(std::span<const core::Pose2> poses) {
  if (!params_.graph.enabled || poses.size() != graph_.nodes()) return false;
  for (std::uint32_t i = 0; i < poses.size(); ++i) graph_.set_pose(i, poses[i]);
  static_cast<void>(move_to_graph());
  remerge();
  return true;
}

}  // namespace nbvscout::layout
