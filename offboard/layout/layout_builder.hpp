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
// With graph.enabled (the default) every merged view is also a node of a
// pose graph (ViewGraph): odometry and alignment edges to the previous
// merged view, and loop closures to earlier views it overlaps. optimise()
// solves the graph and moves every view, the path and the estimate to the
// optimised poses; with `remerge` it rebuilds F, the small objects and the
// transient objects from the local models at those poses, in merge order,
// with the same union and fusion, and swaps them in at once. The caller
// chooses when (optimisation_due() says a loop closed): the NBV session
// after a view, `nbvscout layout` on loop closures and at the end.
//
// Memory: the model plus the aligner's and merger's indexes, O(N) for a
// layout of N edges, plus the graph: every merged local model and its
// edges. Complexity per step: alignment (see ModelAligner) plus
// O(N log N) for the merge, plus O(V) to pick the reference views among V,
// plus the loop-closure search (ViewGraph::close_loops); optimise one
// PoseGraph::optimise plus, with remerge, V merges.
#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <utility>
#include <vector>

#include "offboard/layout/layout_model.hpp"
#include "offboard/layout/layout_params.hpp"
#include "offboard/layout/local_model.hpp"
#include "offboard/layout/model_aligner.hpp"
#include "offboard/layout/region_merger.hpp"
#include "offboard/layout/transient_detector.hpp"
#include "offboard/layout/view_graph.hpp"
#include "offboard/posegraph/pose_graph.hpp"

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
  // With the graph: the merged view's node and the edges it added
  // (odometry, alignment, loop closures; journaled for replay).
  std::uint32_t node = 0;
  std::vector<posegraph::Edge> edges;
  std::size_t loops = 0;      // loop-closure edges among them
  double loop_s = 0.0;        // wall time of the loop-closure search (s)
};

struct GraphReport {
  posegraph::OptimiseReport solve;
  bool remerged = false;
  double remerge_s = 0.0;     // wall time of the re-merge (s)
  double max_shift_m = 0.0;   // how far the views moved: the largest ...
  double mean_shift_m = 0.0;  // ... and the mean
  std::size_t nodes = 0;
  std::size_t edges = 0;
  std::size_t loops = 0;      // loop-closure edges in the graph
};

class LayoutBuilder {
 public:
  // `params` must have passed validate().
  explicit LayoutBuilder(const LayoutParams& params);

  // A local model with the odometry pose it was taken at (only increments
  // of odometry are used).
  StepReport add(const LocalModel& local, const core::Pose2& odometry);
  // A local model with its prior pose in the world frame; `align` false
  // merges it there without alignment. `translation_sigma_m` > 0 is the
  // prior's translation uncertainty for this step where the caller knows it
  // (ModelAligner::align weighs odometry with it in a degenerate
  // direction); otherwise alignment.prior_translation_sigma_m.
  StepReport add_at(const LocalModel& local, const core::Pose2& prior, bool align, double translation_sigma_m = 0.0);
  // A journaled local model merged at its journaled estimate, with its
  // journaled graph edges (journal replay: the model and graph as they were).
  StepReport replay_at(const LocalModel& local, const core::Pose2& estimate, std::span<const posegraph::Edge> edges);
  // Tracking between merged views: `local` (a scan streamed while the
  // robot drives) aligned at `prior` with the reference a step would use,
  // but neither merged nor a graph node nor a path entry. Unreliable (with
  // its reason) when there is nothing to align with.
  [[nodiscard]] AlignmentResult align_only(const LocalModel& local, const core::Pose2& prior);
  // The estimate moves from `prior` (the last estimate composed with the
  // odometry since) to `pose`, found by tracking: the next prior starts
  // there, and the odometry since the last merged view takes in the
  // increment to `prior`, so the next view's odometry edge stays odometry.
  void move_estimate(const core::Pose2& prior, const core::Pose2& pose);
  // The next prior is not the last estimate composed with odometry (the
  // robot restarted): no odometry edge to the next merged view.
  void break_odometry() noexcept { since_node_.reset(); }

  [[nodiscard]] bool graph_enabled() const noexcept { return params_.graph.enabled; }
  [[nodiscard]] bool optimisation_due() const noexcept { return params_.graph.enabled && graph_.optimisation_due(); }
  // Optimises the graph and moves the views, the path and the estimate;
  // `remerge` rebuilds F from the local models at the new poses.
  GraphReport optimise(bool remerge);
  // Puts node i at poses[i] (a journaled optimisation) and re-merges; false
  // if the count is not the graph's.
  bool apply_poses(std::span<const core::Pose2> poses);
  [[nodiscard]] const ViewGraph& graph() const noexcept { return graph_; }
  // The latest step's pose estimate (moved by optimise() with its view).
  [[nodiscard]] const core::Pose2& estimate() const noexcept { return estimate_; }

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
  std::vector<std::uint32_t> reference_owner_;  // the view (= graph node) of each reference segment
  std::vector<std::pair<double, std::size_t>> nearest_;
  ViewGraph graph_;
  // The odometry since the last merged view (nullopt: broken, or none yet).
  std::optional<core::Pose2> since_node_;
  // Per path entry: the node it is (is_node) or the last node before it (-1: none).
  struct PathLink {
    std::int64_t node = -1;
    bool is_node = false;
  };
  std::vector<PathLink> path_links_;

  StepReport step(const LocalModel& local, const core::Pose2& prior, bool align,
                  const std::span<const posegraph::Edge>* journaled, double translation_sigma_m = 0.0);
  void select_reference(const core::Pose2& prior);
  // Moves views, path and estimate to the graph's poses.
  GraphReport move_to_graph();
  void remerge();
};

}  // namespace nbvscout::layout
