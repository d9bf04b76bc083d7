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

}  // namespace

LayoutBuilder::LayoutBuilder(const LayoutParams& params)
    : params_(params),
      aligner_(params.align),
      merger_(params.merge),
      transients_(params.merge),
      model_{SafeRegion{}, {}, SmallObjectMap(params.merge.small_object_merge_radius_m), {}, {}} {}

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
  for (const auto& [distance, i] : nearest_) {
    const MergedView& v = views[i];
    for (const LocalSegment& s : v.segments) {
      reference_.push_back(ModelSegment{v.pose.apply(s.a), v.pose.apply(s.b), s.a_real_end, s.b_real_end,
                                        s.a_half_gap_m, s.b_half_gap_m});
    }
  }
  aligner_.set_model(reference_);
}

StepReport LayoutBuilder::add(const LocalModel& local, const core::Pose2& odometry) {
  const core::Pose2 prior = started_ ? estimate_.compose(odometry_.between(odometry)) : odometry;
  odometry_ = odometry;
  return add_at(local, prior, started_);
}

StepReport LayoutBuilder::add_at(const LocalModel& local, const core::Pose2& prior, bool align) {
  StepReport report;
  report.step = step_++;
  report.prior = prior;
  report.alignment.pose = prior;
  if (!std::isfinite(prior.x) || !std::isfinite(prior.y) || !std::isfinite(prior.theta)) {
    report.alignment.pose = estimate_;
    report.alignment.reason = "the prior pose is not finite";
    model_.path.push_back(SensingPosition{estimate_, local.stamp_s, false, false});
    return report;
  }
  started_ = true;
  if (align && !model_.views.empty()) {
    const auto t0 = std::chrono::steady_clock::now();
    select_reference(prior);
    report.alignment = aligner_.align(local, prior);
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
  }
  model_.path.push_back(SensingPosition{estimate_, local.stamp_s, report.merged, report.alignment.reliable});
  return report;
}

}  // namespace nbvscout::layout
