// ModelAligner: the transform that aligns a local model with the layout,
// after Gonzalez-Banos et al. (1999), section 3 ("Model alignment"), which
// follows the randomised substructure matching of Finn et al. (1998).
//
//   0. Odometry pre-aligns: the prior pose T0 (previous estimate composed
//      with the odometry increment) seeds everything, gates hypotheses
//      (rotation_gate, translation_gate) and is one hypothesis itself.
//   1. Pairs of local segments (u1, u2), drawn at random with probability
//      proportional to length and at least min_pair_angle from parallel,
//      are matched to pairs (v1, v2) of layout segments with the same
//      directed angle between them (free space is on the left of every
//      segment, so a wall never matches its back face). Layout segments are
//      bucketed by direction, so v1 and v2 are looked up, not searched. Each
//      correspondence gives T by least squares: the rotation from the
//      angles, the translation from the two lines. The longest local
//      segments are also matched alone (rotation and offset from the line,
//      the along component from T0), for views whose segments are parallel.
//   2. Every hypothesis is scored by the local length that matches under it
//      (direction within match_angle, ends within coarse_match_distance of a
//      layout line, overlapping along it), less a penalty for its distance
//      from T0 in odometry's sigmas; the best keep_hypotheses are refined:
//      all matching segments form a new correspondence, T is recomputed
//      (LinePoseSolver; Simpson weights integrate each segment's squared
//      distance exactly; Cauchy down-weighting), and the tolerance shrinks
//      towards match_distance. The best refined T is refined once more with
//      the local readings themselves (point to line, point_iterations).
//   3. Its quality is the matched fraction of the usable local length; it
//      is reliable only when the matched length, the quality and the RMS
//      residual all pass their thresholds. An unreliable result reports why
//      and keeps the prior pose; the caller must not merge it silently.
//   Degenerate directions (the parallel case: a corridor's parallel walls
//   leave the translation along them free, a single wall along it): at
//   every refinement step the eigen-decomposition of the matched lines'
//   translation information (LinePoseSolver::information, the Schur
//   complement of sum w J J^T: their normals' n n^T with the rotation
//   eliminated) gives its weakest direction d and eigenvalue l (metres of
//   perpendicular length). The lines then know the translation along d to
//   a variance s^2 / l, s the uncertainty of one matched metre's offset:
//   not the range noise but the association, match_distance (any line that
//   close would have matched as well). d is degenerate when that variance
//   exceeds odometry's, sigma_t^2, that is when l < s^2 / sigma_t^2, or
//   when l is below min_along_information, a numerical floor. sigma_t is
//   prior_translation_sigma, a whole step's, unless the caller knows
//   better (ExplorationSession: the stops of one 360 deg view, turned in
//   place, explorer.view_turn_translation_sigma_m). With the defaults
//   (5 cm, 15 cm) l must reach 0.11 m.
//   The lines' (and so the sampled hypothesis') estimate along d is then
//   dropped: the component is the inverse-variance mean of odometry's and
//   of the matched real polyline ends' median offset (sigma endpoint_sigma
//   / sqrt(ends)), and the rest of the pose is solved with it held. The
//   ends are matched with the view placed where odometry puts it along d,
//   not where the hypothesis does: a corridor's door jambs repeat, and ends
//   matched from a hypothesis shifted along it would confirm the shift.
//   4. A reliable result carries its information matrix, for the pose
//   graph: the matched lines' sum w J J^T at the pose found over
//   match_distance^2 (each matched metre one offset known to that), and,
//   along a degenerate direction d, only what the real ends know
//   (ends / endpoint_sigma^2) or nothing: odometry's part there is
//   odometry's own edge, not the alignment's. When the model segments
//   were given owners (the views they come from), the same information is
//   also split by owner: the lines each view's segments matched (the real
//   ends' part goes to the owner that matched most), one pose graph edge
//   from each view.
//
// The random generator belongs to the aligner and is seeded from the
// parameters, so runs are reproducible.
//
// Memory: O(M) for the M layout segments (index and buckets) plus O(k + H)
// per alignment. Complexity: set_model O(M); align O(S * C * b + H * k * q)
// for S samples, C candidates within the rotation gate, b segments per
// direction bucket, H <= max_hypotheses scored hypotheses, k local segments
// and q layout segments near each.
#pragma once

#include <Eigen/Dense>

#include <cstddef>
#include <cstdint>
#include <random>
#include <span>
#include <string_view>
#include <unordered_set>
#include <vector>

#include "core/pose2.hpp"
#include "core/vec2.hpp"
#include "offboard/layout/layout_params.hpp"
#include "offboard/layout/line_pose_solver.hpp"
#include "offboard/layout/local_model.hpp"
#include "offboard/layout/safe_region.hpp"
#include "offboard/layout/segment_grid.hpp"

namespace nbvscout::layout {

enum class AlongSource : std::uint8_t { kLines, kEndpoints, kOdometry };

struct AlignmentResult {
  core::Pose2 pose;                 // sensor pose in the world frame
  bool reliable = false;
  std::string_view reason;    // why it is unreliable (empty when reliable)
  double matched_m = 0.0;     // local length matched under the final tolerance
  double usable_m = 0.0;      // local length that could be matched
  double quality = 0.0;       // matched_m / usable_m
  double rms_m = 0.0;         // RMS distance of the matched local segments to their lines
  bool parallel = false;      // the parallel-corridor case
  AlongSource along = AlongSource::kLines;
  std::size_t hypotheses = 0; // distinct hypotheses scored
  // Of (x, y, theta) in the world frame (1/m^2, 1/(m rad), 1/rad^2); zero unless reliable.
  Eigen::Matrix3d information = Eigen::Matrix3d::Zero();
  // The same split by the owners given to set_model (empty without owners).
  std::vector<std::pair<std::uint32_t, Eigen::Matrix3d>> information_by_owner;
};

class ModelAligner {
 public:
  explicit ModelAligner(const AlignParams& params);

  // Indexes the layout's solid edges (call after every merge).
  void set_model(const SafeRegion& region);
  // Indexes these segments (world frame, free space on their left) instead;
  // `owners` (empty, or one per segment) names the view each comes from.
  void set_model(std::span<const ModelSegment> segments, std::span<const std::uint32_t> owners = {});

  // `translation_sigma_m`: odometry's translation uncertainty for this
  // step, which weighs it in a degenerate direction (the parallel case);
  // alignment.prior_translation_sigma_m when not given.
  [[nodiscard]] AlignmentResult align(const LocalModel& local, const core::Pose2& prior);
  [[nodiscard]] AlignmentResult align(const LocalModel& local, const core::Pose2& prior, double translation_sigma_m);

 private:
  struct Seg {
    core::Vec2 a;
    core::Vec2 b;
    core::Vec2 u;           // unit direction
    core::Vec2 n;           // unit normal, on the free side (left)
    double c = 0.0;   // n . a
    double length = 0.0;
    double angle = 0.0;
    bool a_end = false;  // a real end (local) / a terminal end (layout)
    bool b_end = false;
    core::Vec2 a_tip;          // where the surface is estimated to end beyond a
    core::Vec2 b_tip;
  };
  struct Hypothesis {
    core::Pose2 pose;
    double score = 0.0;
  };
  struct Evaluation {
    double matched = 0.0;
    double rms = 0.0;
  };

  void prepare_local(const LocalModel& local);
  void gather_candidates(const core::Pose2& prior);
  void sample_hypotheses(const core::Pose2& prior);
  void consider(const core::Pose2& pose, const core::Pose2& prior);
  [[nodiscard]] double quick_score(const core::Pose2& pose);
  // Odometry prior as a penalty on a hypothesis (metres of matched length).
  [[nodiscard]] double prior_penalty(const core::Pose2& pose, const core::Pose2& prior) const;
  // Refines `start`; fills `out` with the final evaluation.
  [[nodiscard]] core::Pose2 refine(const core::Pose2& start, const core::Pose2& prior, Evaluation& out, bool& parallel,
                             AlongSource& along);
  // Adds the constraints of local segment `u` under `pose` within `tol`;
  // returns the matched length (at most u's length).
  // Point-to-line refinement with the local readings; returns the pose and the points' RMS.
  [[nodiscard]] core::Pose2 refine_points(const core::Pose2& start, const core::Pose2& prior, bool& parallel, AlongSource& along,
                                    double& rms);
  // Detects a degenerate translation direction of the solver's constraints
  // and sets `pin` to it, with the component fused from odometry and real ends.
  void pin_weak_direction(const core::Pose2& pose, const core::Pose2& prior, std::optional<core::Vec2>& pin, double& target,
                          bool& parallel, AlongSource& along);
  // With `by_owner`, each match's constraints also go to its owner's solver.
  double match_segment(const Seg& u, const core::Pose2& pose, double tol, LinePoseSolver* solver, double& sq_sum,
                       double& weight_sum, std::vector<LinePoseSolver>* by_owner = nullptr);
  // Median along `direction` of the matched real ends' offsets; `count` of them.
  // The information of a reliable `pose` (step 4 above), split by owner into `res`.
  void information_at(const core::Pose2& pose, bool parallel, AlignmentResult& res);
  [[nodiscard]] bool endpoint_offset(const core::Pose2& pose, core::Vec2 direction, double& offset, std::size_t& count);

  AlignParams params_;
  double translation_sigma_m_ = 0.0;  // this alignment's odometry sigma (align)
  std::mt19937_64 rng_;
  std::vector<Seg> model_;
  std::vector<core::Vec2> model_a_;
  std::vector<core::Vec2> model_b_;
  SegmentGrid grid_;
  std::vector<Seg> local_;
  const std::vector<SurfacePoint>* points_ = nullptr;
  std::vector<double> cumulative_;
  std::vector<std::uint32_t> order_;
  std::vector<std::uint32_t> candidates_;
  std::vector<std::vector<std::uint32_t>> buckets_;  // candidates by direction
  std::vector<Hypothesis> hypotheses_;
  std::unordered_set<std::uint64_t> seen_;
  std::vector<double> offsets_;
  std::vector<std::uint32_t> near_;
  LinePoseSolver solver_;
  std::vector<std::uint32_t> model_slot_;   // per model segment: its owner's slot
  std::vector<std::uint32_t> owners_;       // per slot: the owner
  std::vector<LinePoseSolver> owner_solvers_;
};

}  // namespace nbvscout::layout
