// LayoutBuilder: the per-position loop of the paper's model construction.
// For each local model: pre-align with odometry (the previous estimate
// composed with the odometry increment), align with the layout's polylines
// (ModelAligner), and, if the alignment is reliable, detect transient
// objects (TransientDetector), merge f into F (RegionMerger: union, labels,
// fusion), add the small objects, and keep the view's polylines.
//
// Alignment reference: the polylines of the last recent_views merged views
// plus those of the nearby_views merged views taken nearest the prior, each
// carried into the world by its own pose. The paper aligns with P, the
// solid edges of F; but F's union keeps the outermost copy of every wall,
// so each misplaced view pushes walls outwards for good, and on the intel
// log aligning with F's solid edges gave a median per-step error of about
// 3.5 cm against 2.3 cm with the views' own polylines. F is still built
// exactly as the paper says; only the matching uses the views.
// An unreliable alignment is reported and flagged in the path; its local
// model is left out, or, with align.merge_unreliable, merged at the best
// pose found. The first local model is merged at its
// odometry pose, which fixes the world frame; so is any local model while
// the layout is still empty. A prior that is not finite (NaN odometry) is
// reported and its local model left out.
//
// Memory: the model plus the aligner's and merger's indexes, O(N) for a
// layout of N edges. Complexity per step: alignment (see ModelAligner) plus
// O(N log N) for the merge, plus O(V) to pick the reference views among V.
#pragma once

#include <cstdint>
#include <utility>
#include <vector>

#include "offboard/layout/layout_model.hpp"
#include "offboard/layout/layout_params.hpp"
#include "offboard/layout/local_model.hpp"
#include "offboard/layout/model_aligner.hpp"
#include "offboard/layout/region_merger.hpp"
#include "offboard/layout/transient_detector.hpp"

namespace nbvscout::layout {

struct StepReport {
  std::uint32_t step = 0;
  core::Pose2 prior;
  AlignmentResult alignment;  // alignment.pose is the estimate
  bool aligned = false;       // an alignment was attempted
  bool merged = false;
  MergeStats merge;
  std::size_t transients_found = 0;
  std::size_t small_objects_seen = 0;
  double align_s = 0.0;       // wall time of the alignment (s)
  double merge_s = 0.0;       // wall time of transient detection, merge and re-indexing (s)
};

class LayoutBuilder {
 public:
  // `params` must have passed validate().
  explicit LayoutBuilder(const LayoutParams& params);

  // A local model with the odometry pose it was taken at (only increments
  // of odometry are used).
  StepReport add(const LocalModel& local, const core::Pose2& odometry);
  // A local model with its prior pose in the world frame; `align` false
  // merges it there without alignment.
  StepReport add_at(const LocalModel& local, const core::Pose2& prior, bool align);

  [[nodiscard]] const LayoutModel& model() const noexcept { return model_; }
  [[nodiscard]] LayoutModel& model() noexcept { return model_; }

 private:
  LayoutParams params_;
  ModelAligner aligner_;
  RegionMerger merger_;
  TransientDetector transients_;
  LayoutModel model_;
  bool started_ = false;
  core::Pose2 estimate_;
  core::Pose2 odometry_;
  std::uint32_t step_ = 0;
  std::vector<ModelSegment> reference_;
  std::vector<std::pair<double, std::size_t>> nearest_;

  void select_reference(const core::Pose2& prior);
};

}  // namespace nbvscout::layout
