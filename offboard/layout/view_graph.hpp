// ViewGraph: the pose graph of a layout's merged views, after the graph
// SLAM of Karto and Cartographer, answering the paper's section 6 (a
// matching transform computed locally and never revised lets error pile up
// along corridors and around loops). Every merged view is a node, kept with
// its local model; its edges:
//   - odometry from the previous merged view: the increment the prior was
//     made with, sigma growing with the distance travelled and the turn
//     (GraphParams);
//   - its alignment (ModelAligner): one edge from each reference view
//     whose polylines it matched, the two poses' relative pose with that
//     view's share of the alignment's information carried into its frame
//     (the views the alignment used hold the new one where the layout
//     has it, not only its predecessor: a chain of relative edges alone
//     lets the graph rotate about its first view); along a degenerate
//     direction it knows nothing but the real ends, so there odometry
//     decides;
//   - loop closures (close_loops): the view aligned alone with each of a
//     few earlier, non-recent views that share polylines within R with it,
//     kept when reliable, well matched, and consistent with the graph: the
//     loop's innovation against the view's pose, under the loop's
//     information and the drift that the path between the two views may
//     have built up (loop_drift_*), passes a chi-square gate (PoseFusion).
//     A loop closed on a wrong wall is as "reliable" as a right one; its
//     disagreement with everything else is what gives it away.
// Every edge carries Cauchy's loss (posegraph::PoseGraph), so a wrong match
// or a wheel slip cannot bend the building. optimise() solves the graph; the
// caller (LayoutBuilder) re-merges the views at the new poses.
//
// Memory: O(V) local models and O(E) edges. Complexity: add_view O(1);
// close_loops O(V + sum of candidate segments) to pick candidates plus up
// to loop_candidates ModelAligner::align; optimise see PoseGraph.
#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <vector>

#include "core/pose2.hpp"
#include "offboard/layout/layout_model.hpp"
#include "offboard/layout/layout_params.hpp"
#include "offboard/layout/local_model.hpp"
#include "offboard/layout/model_aligner.hpp"
#include "offboard/posegraph/pose_graph.hpp"

namespace nbvscout::layout {

class ViewGraph {
 public:
  explicit ViewGraph(const LayoutParams& params);

  // A merged view at `pose`; `odometry` the increment from the previous
  // merged view (nullopt: none, e.g. the robot restarted), `alignment` the
  // reliable alignment that placed it (nullptr: not aligned). Returns its
  // node and appends the edges added to `added`.
  std::uint32_t add_view(const LocalModel& local, const core::Pose2& pose, const std::optional<core::Pose2>& odometry,
                         const AlignmentResult* alignment, std::vector<posegraph::Edge>& added);
  // A merged view and its journaled edges, as they were (replay).
  std::uint32_t replay_view(const LocalModel& local, const core::Pose2& pose, std::span<const posegraph::Edge> edges);
  // Loop closures of the latest node against earlier merged `views` (the
  // layout's, node i at views[i]); appends the edges added to `added` and
  // returns their number.
  std::size_t close_loops(std::span<const MergedView> views, std::vector<posegraph::Edge>& added);

  // Loop edges were added since the last optimise().
  [[nodiscard]] bool optimisation_due() const noexcept { return loops_since_ > 0; }
  [[nodiscard]] posegraph::OptimiseReport optimise();
  void set_pose(std::uint32_t node, const core::Pose2& pose) { graph_.set_pose(node, pose); }

  [[nodiscard]] std::size_t nodes() const noexcept { return graph_.nodes(); }
  [[nodiscard]] std::span<const core::Pose2> poses() const noexcept { return graph_.poses(); }
  [[nodiscard]] std::span<const posegraph::Edge> edges() const noexcept { return graph_.edges(); }
  [[nodiscard]] const LocalModel& local(std::uint32_t node) const { return locals_.at(node); }
  [[nodiscard]] std::size_t loop_edges() const noexcept { return loops_; }
  // Loop alignments left out because they disagree with the graph.
  [[nodiscard]] std::size_t loops_gated() const noexcept { return loops_gated_; }

  // The odometry edge's information for an increment (GraphParams' sigmas).
  [[nodiscard]] Eigen::Matrix3d odometry_information(const core::Pose2& increment) const;

 private:
  LayoutParams params_;
  posegraph::PoseGraph graph_;
  std::vector<LocalModel> locals_;
  ModelAligner loop_aligner_;
  std::vector<ModelSegment> reference_;
  std::vector<std::pair<double, std::uint32_t>> candidates_;
  std::optional<core::Pose2> last_search_;
  std::vector<double> travel_;  // per node: the path to it along the estimates (m)
  std::size_t loops_ = 0;
  std::size_t loops_gated_ = 0;
  std::size_t loops_since_ = 0;

  [[nodiscard]] double overlap_m(const MergedView& a, const MergedView& b) const;
  std::uint32_t add_node(const LocalModel& local, const core::Pose2& pose);
  // The covariance of the drift over `path_m` of path (GraphParams::loop_drift_*).
  [[nodiscard]] Eigen::Matrix3d drift_covariance(double path_m) const;
};

}  // namespace nbvscout::layout
