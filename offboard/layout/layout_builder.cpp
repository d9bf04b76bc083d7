#include "offboard/layout/layout_builder.hpp"

#include <chrono>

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
      model_{SafeRegion{}, SmallObjectMap(params.merge.small_object_merge_radius_m), {}, {}} {}

void LayoutBuilder::reindex() { aligner_.set_model(model_.region); }

StepReport LayoutBuilder::add(const LocalModel& local, const Pose2& odometry) {
  const Pose2 prior = started_ ? estimate_.compose(odometry_.between(odometry)) : odometry;
  odometry_ = odometry;
  return add_at(local, prior, started_);
}

StepReport LayoutBuilder::add_at(const LocalModel& local, const Pose2& prior, bool align) {
  StepReport report;
  report.step = step_++;
  report.prior = prior;
  report.alignment.pose = prior;
  started_ = true;
  if (align && !model_.region.empty()) {
    const auto t0 = std::chrono::steady_clock::now();
    report.alignment = aligner_.align(local, prior);
    report.align_s = seconds_since(t0);
    report.aligned = true;
  } else {
    report.alignment.reliable = true;  // nothing to align with: merged at the prior
  }
  estimate_ = report.alignment.pose;
  const bool merge = report.alignment.reliable && !local.empty();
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
    aligner_.set_model(model_.region);
    report.merge_s = seconds_since(t0);
    report.merged = true;
  }
  model_.path.push_back(SensingPosition{estimate_, local.stamp_s, report.merged, report.alignment.reliable});
  return report;
}

}  // namespace nbvscout::layout
