// ExplorationSession: the offboard NBV process's exploration loop
// (Gonzalez-Banos et al. 1999, sections 3-5) as a pure state machine. It is
// fed timestamped events (robot connected or gone, a LocalModel, a Status,
// a user request, time passing) and returns the commands to send, the
// records to journal and the answers to the user; it touches no descriptor.
//
//   WaitingForRobot -> Sensing: View360 sent; each of its four view-stop
//     models is pre-aligned by odometry (the last estimate composed with the
//     odometry increment since its model), aligned and merged
//     (LayoutBuilder::add_at), and its estimate kept;
//   -> Planning: NbvPlanner on F from the robot's estimated position,
//     avoiding past sensing positions and failed goals (or a frontier
//     baseline, FrontierPlanner, when the planner's strategy says so); the termination
//     test, no candidate or max_views ends in Complete (kStop sent);
//   -> Driving: the waypoint path is carried from F's frame into the
//     robot's odometry frame by T = odometry(sensor) * estimate(sensor)^-1
//     of the latest aligned model, so every path command carries the
//     computed transform back to the robot: the robot never learns its
//     corrected pose, it is sent targets already corrected. The remaining
//     path (waypoints not yet passed) is re-sent every resend_period_s
//     (the robot's motion watchdog stops the base 1 s after the last
//     motion command). Arrival is the Status odometry within
//     arrival_tolerance_m of the goal; the goal is given up (recorded,
//     avoided, and a new plan made) after goal_timeout_s plus twice the
//     path's length at cruise_speed_m_s, or when the robot
//     reports kStopped / kFault stop_grace_s after the path was sent;
//   -> Sensing ... Complete, or Stopped (stop()).
// While the robot reports kFault (e.g. its drives faulted on a wall) no new
// goal is planned; planning resumes when the fault clears. max_failed_in_row
// goals given up in a row end the run as "stuck". A goal given up because
// the robot's protective stop holds it (Status fault kProtectiveStop: its
// laser saw the path blocked where F is clear) is followed by a new 360 deg
// view where the robot stands, not by a plan on the same model; a view
// that times out while the protective stop holds counts as a goal given up.
// Places the robot drove through count as places it stood in the planner's
// anchors and reachability (nbv::FreeSpaceGraph anchors, FreeEdgeCloser):
// one is kept every robot radius + clearance of path while driving, in the
// sensor frame of the stop merged last before it, so that it moves with
// that stop when the pose graph moves it. A doorway the robot drove
// through, that F later pinched shut (a jamb fitted nearer, a re-merge at
// optimised poses), stays a passage; without them a robot that drove into a
// room through such a door found nothing else reachable, every long free
// edge elsewhere closed out of reach, and the run ended `complete` with
// rooms unexplored (hospital_section seed 1). Not journaled: after an NBV
// restart only the sensing positions count, until the robot drives again.
// Paths are planned in F, which leaves small objects out (a post, a wall's
// end seen head-on). A robot standing nearer one than its radius plus half
// the path clearance (stopped by its protective field beside it) would be
// sent along paths that start into it and stop again each time; it is first
// sent straight away from the object's centre, to the radius plus the whole
// clearance (where that point and the way to it lie in F), and the plan is
// made from there.
// Pause holds the robot (kStop) without leaving the phase; resume re-issues
// the phase's command. Commands are never queued while the robot is gone;
// on reconnect the phase resumes: the path is sent again, or View360 if the
// view was incomplete (the stops already merged stay merged).
// Tracking while driving (explorer.track_while_driving, the default): the
// session turns continuous mode on at every connection, and each streamed
// model (view_stop 0) that arrives while driving is aligned with the
// layout's reference (LayoutBuilder::align_only) from the estimate composed
// with odometry, never merged. A reliable one matching track_min_quality is
// fused with that prior by their uncertainties, an extended Kalman update
// in information form: the prior's covariance is the estimate's at the last
// merged stop (track_sigma_m, track_sigma_rad) grown by the odometry since
// (track_sigma_per_m, track_sigma_rad_per_m, track_sigma_rad_per_rad, per
// metre and radian), the alignment's its matched lines' information (none
// along a corridor's axis, so there odometry decides), unless the
// innovation's chi-square over the directions the lines fix exceeds
// track_gate_chi2 (a wrong association: left out, counted). The fused pose is
// the new estimate: the transform to odometry follows it, and the remaining
// path and goal are carried into the odometry frame again, so the robot
// follows its path in F and the next view's first stop is pre-aligned from
// a fraction of a second of odometry rather than a whole drive's (without
// it that stop, which faces new space and often matches too little to
// align, was merged at the drive's odometry error). Tracking is not
// journaled: after an NBV restart the transform is the last merged stop's
// until the next streamed model. Otherwise streamed models are for
// display only.
// New robot boot: on_connected() carries the robot's boot identity from
// the link's Hello. A boot other than the one whose odometry the session
// holds means the robot program restarted and its odometry frame began
// again at (0, 0, 0) wherever the robot stood, so every odometry-frame
// value held (the transform, the path, the last Status) is void:
//   -> Relocalising: no motion command is sent; View360 is. Its four stops
//     are held, not merged; when the fourth arrives they are put together
//     (by the new odometry's increments) into one 360 deg local model and
//     aligned by the layout's ModelAligner with no odometry prior (any
//     heading, relocalise_window_m around the last known pose, prior weight
//     zero, many more hypotheses) against the views merged nearest the last
//     known pose. Reliable and at least relocalise_min_quality: each stop is
//     merged (aligned once more from that pose), the transform to the new
//     odometry frame follows from them, kRelocalised is journaled and the
//     phase the reboot interrupted goes on (a view counts as done; a goal
//     gets a new path from where the robot is). Otherwise the view is
//     dropped, kRelocalisationFailed journaled and a new view taken, still
//     without motion; relocalise_attempts failures end the run.
// Pose graph (issue 17, layout::ViewGraph): every merged stop is a node;
// its edges are journaled with its kModel record. When a view is done and
// a loop closed since the last optimisation, the graph is optimised and
// the layout re-merged at the new poses (LayoutBuilder::optimise) before
// the next plan, so the planner, the monitor and the outputs see the new
// model at once; kGraph journals the poses. The estimate moves with its
// view, and so the transform to the odometry frame: the robot is sent
// targets corrected by the optimisation. A relocalisation breaks the
// odometry chain (no odometry edge across a reboot).
// Path length: path_m sums the Status odometry's increments within one
// boot, and is journaled (kPath) every path_record_m.
// Restart: replay_model()/replay_record() rebuild the layout and the
// session from the journal (each model merged at its journaled estimate
// without alignment, so the model is the same), then the phase resumes at
// the first connection.
//
// Memory: the layout model and planner indexes (see LayoutBuilder,
// NbvPlanner) plus O(views + waypoints) and the estimate's 3x3 covariance; while relocalising, the held
// stops (four local models) and the reference segments of 16 views.
// Complexity: on_model one LayoutBuilder step (a tracked model one
// ModelAligner::align, a 3x3 inverse and O(waypoints)); a relocalisation one
// ModelAligner::align with up to 20000 hypotheses plus four steps; a plan
// one NbvPlanner::plan; the rest O(waypoints).
#pragma once

#include <Eigen/Dense>

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "offboard/explorer/explorer_params.hpp"
#include "offboard/explorer/session_types.hpp"
#include "offboard/layout/layout_builder.hpp"
#include "offboard/layout/layout_params.hpp"
#include "offboard/layout/model_aligner.hpp"
#include "offboard/nbv/frontier_planner.hpp"
#include "offboard/nbv/nbv_planner.hpp"
#include "offboard/nbv/planner_params.hpp"

namespace nbvscout::explorer {

class ExplorationSession {
 public:
  // Every parameter set must have passed its validate().
  ExplorationSession(const ExplorerParams& params, const layout::LayoutParams& layout, const nbv::PlannerParams& planner);

  // `robot_boot_id` is the connected robot's boot identity (0: unknown, taken as the same boot).
  void on_connected(double t, std::uint64_t robot_boot_id, Output& out);
  void on_connected(double t, Output& out) { on_connected(t, 0, out); }
  void on_disconnected(double t, Output& out);
  void on_model(double t, const ModelEvent& model, Output& out);
  void on_status(double t, const StatusEvent& status, Output& out);
  void on_request(double t, const Request& request, Output& out);
  void on_tick(double t, Output& out);
  // SIGINT / SIGTERM: kStop, then Stopped.
  void stop(Output& out);

  // Journal replay, in journal order, before the first connection.
  void replay_model(const ModelEvent& model, const SessionRecord& record);
  void replay_record(const SessionRecord& record);

  [[nodiscard]] Phase phase() const noexcept;
  [[nodiscard]] Phase underlying_phase() const noexcept { return phase_; }
  [[nodiscard]] bool paused() const noexcept { return paused_; }
  [[nodiscard]] bool continuous() const noexcept { return continuous_; }
  [[nodiscard]] bool connected() const noexcept { return connected_; }
  [[nodiscard]] bool finished() const noexcept { return phase_ == Phase::kComplete || phase_ == Phase::kStopped; }
  [[nodiscard]] const std::string& stop_reason() const noexcept { return stop_reason_; }
  // The free edges the last plan closed as unobservable, with their reasons (nbv::FreeEdgeCloser).
  [[nodiscard]] const std::vector<nbv::ClosedEdge>& closed_edges() const noexcept { return closed_edges_; }
  [[nodiscard]] const std::string& message() const noexcept { return message_; }
  [[nodiscard]] std::uint32_t views() const noexcept { return views_; }
  [[nodiscard]] double path_m() const noexcept { return path_m_; }
  [[nodiscard]] const layout::LayoutModel& model() const noexcept { return builder_.model(); }
  [[nodiscard]] const std::vector<core::Vec2>& visited() const noexcept { return visited_; }
  // Places on the robot's drives, one every robot radius + clearance of path (F's frame as it is now).
  [[nodiscard]] std::vector<core::Vec2> driven_places() const;
  [[nodiscard]] const std::vector<core::Vec2>& failed_goals() const noexcept { return failed_; }
  [[nodiscard]] const std::optional<core::Vec2>& goal() const noexcept { return goal_; }
  // The remaining path in F's frame.
  [[nodiscard]] std::vector<core::Vec2> path() const;
  [[nodiscard]] const std::vector<nbv::ScoredCandidate>& candidates() const noexcept { return planner_.scored(); }
  // Planning steps taken so far and the wall time of the latest (s).
  [[nodiscard]] std::uint32_t plans() const noexcept { return plans_; }
  [[nodiscard]] double last_plan_s() const noexcept { return last_plan_s_; }
  // The robot (centre and heading) in F's frame, from the latest Status.
  [[nodiscard]] core::Pose2 robot_pose() const noexcept;
  // F's frame to the odometry frame (identity before the first model).
  [[nodiscard]] core::Pose2 to_odometry() const noexcept;
  [[nodiscard]] std::uint64_t models_merged() const noexcept { return models_merged_; }
  // Pose graph optimisations so far and the latest one's report.
  [[nodiscard]] std::uint32_t optimisations() const noexcept { return optimisations_; }
  [[nodiscard]] const layout::ViewGraph& graph() const noexcept { return builder_.graph(); }
  [[nodiscard]] const layout::GraphReport& last_optimisation() const noexcept { return last_graph_; }
  [[nodiscard]] bool relocalising() const noexcept;
  [[nodiscard]] std::uint32_t relocalisations() const noexcept { return relocalisations_; }
  [[nodiscard]] std::uint32_t relocalisation_failures() const noexcept { return relocalisation_failures_; }
  // Distinct robot boots seen (connections and journal).
  [[nodiscard]] std::uint32_t robot_boots() const noexcept { return robot_boots_; }
  [[nodiscard]] std::uint64_t robot_boot_id() const noexcept { return boot_; }
  [[nodiscard]] std::uint64_t models_streamed() const noexcept { return models_streamed_; }
  // Streamed models whose alignment moved the estimate (tracking while driving).
  [[nodiscard]] std::uint64_t models_tracked() const noexcept { return models_tracked_; }
  // Streamed models whose reliable alignment disagreed with the prior beyond track_gate_chi2 (left out).
  [[nodiscard]] std::uint64_t models_gated() const noexcept { return models_gated_; }
  // The latest streamed scan's local model and its sensor pose in F's frame.
  [[nodiscard]] const layout::LocalModel& stream_model() const noexcept { return stream_; }
  [[nodiscard]] const core::Pose2& stream_pose() const noexcept { return stream_pose_; }

 private:
  void emit(Output& out, const link::Command& c) const;
  void command(Output& out, link::CommandKind kind) const;
  void enter_sensing(double t, Output& out);
  void view_done(double t, Output& out);
  void plan(double t, core::Vec2 from, Output& out);
  [[nodiscard]] core::Vec2 clear_of_small_objects(core::Vec2 robot) const;
  void keep_driven_place();
  void start_goal(double t, core::Vec2 goal, const std::vector<core::Vec2>& path, bool user, Output& out);
  void send_path(double t, Output& out);
  void set_budget();
  void fail_goal(double t, const std::string& why, Output& out, bool look_again = false);
  void complete(const std::string& reason, Output& out);
  void resume(double t, Output& out);
  void robot_boot(std::uint64_t boot, Output& out);
  void begin_relocalisation(Phase interrupted, const core::Pose2& last_known);
  void start_relocalisation_view(double t, Output& out);
  void relocalise(double t, Output& out);
  // `turned_in_place`: the prior comes from the view's previous stop
  // (explorer.view_turn_translation_sigma_m weighs it).
  void merge_stop(const ModelEvent& m, const core::Pose2& prior, bool align, bool turned_in_place, Output& out);
  // Leaves out of the path the waypoints the robot (its latest status) is
  // within waypoint_pass_m of, never the last.
  void drop_passed_waypoints();
  // A streamed model while driving (explorer.track_while_driving): aligned,
  // and when taken the estimate and the odometry-frame path move.
  void track(const layout::LocalModel& local, const core::Pose2& sensor_odom);
  // The estimate where the layout has it: at a merged stop, or moved by an optimisation.
  void reset_covariance();
  // Optimises the pose graph if a loop closed, journals kGraph, moves the estimate.
  void optimise_graph(Output& out);
  [[nodiscard]] core::Vec2 robot_position() const noexcept;
  [[nodiscard]] core::Pose2 sensor_pose(const core::Pose2& robot) const noexcept;

  ExplorerParams params_;
  nbv::PlannerParams planner_params_;
  layout::LayoutBuilder builder_;
  nbv::NbvPlanner planner_;
  nbv::FrontierPlanner frontier_;  // used instead of planner_ when planner_params_.strategy is a baseline
  std::uint32_t plans_ = 0;
  double last_plan_s_ = 0.0;

  Phase phase_ = Phase::kWaitingForRobot;
  Phase resume_phase_ = Phase::kSensing;  // what the first connection starts
  bool paused_ = false;
  bool connected_ = false;
  std::string stop_reason_;
  std::string message_;
  std::vector<nbv::ClosedEdge> closed_edges_;
  std::vector<layout::ModelSegment> walls_;  // the layout's polylines, for the planner's wall-behind test
  std::vector<core::Vec2> sensed_from_;      // the robot's centre at every merged view and on its drives, F's frame as it is now
  // A place on a drive, in the sensor frame of the view stop merged last before it, so that it moves
  // with that stop when the pose graph moves it.
  struct DrivenPlace {
    std::size_t view = 0;
    core::Vec2 at;
  };
  std::vector<DrivenPlace> driven_;
  double driven_mark_m_ = 0.0;  // path_m_ at the last driven place kept

  bool have_frame_ = false;
  core::Pose2 estimate_;     // sensor, F's frame, of the latest view-stop model
  core::Pose2 odom_sensor_;  // the same sensor pose, odometry frame
  Eigen::Matrix3d covariance_ = Eigen::Matrix3d::Zero();  // of estimate_ (x, y, theta), F's frame, while tracking
  bool have_status_ = false;
  core::Pose2 status_odom_;  // robot, odometry frame

  std::uint32_t views_ = 0;
  double path_m_ = 0.0;
  std::uint8_t stops_ = 0;     // bit k: stop k+1 of the current view merged
  double view_started_t_ = 0.0;
  std::vector<core::Vec2> visited_;
  std::vector<core::Vec2> failed_;
  std::vector<core::Vec2> avoid_;

  bool robot_fault_ = false;         // the latest Status said kFault
  bool protective_stop_ = false;     // the latest Status said the protective stop holds the base
  std::uint32_t failed_in_row_ = 0;
  std::optional<core::Vec2> goal_;   // F's frame
  core::Vec2 goal_odom_;
  std::vector<core::Vec2> path_odom_;  // remaining waypoints, odometry frame
  bool path_pending_ = false;  // a goal restored from the journal: its path is made at the first Status
  double goal_started_t_ = 0.0;
  double goal_budget_s_ = 0.0;  // goal_timeout_s plus twice the path's length at cruise speed
  double path_sent_t_ = 0.0;
  double last_send_t_ = 0.0;

  // Relocalisation after a new robot boot.
  struct HeldStop {
    std::uint32_t model_seq = 0;
    std::uint8_t view_stop = 0;
    core::Pose2 odometry;  // robot, the new boot's odometry frame
    layout::LocalModel local;
  };
  layout::ModelAligner relocaliser_;
  bool continuous_ = false;
  std::vector<layout::ModelSegment> reference_;
  std::vector<HeldStop> held_;        // the relocalisation view's stops so far
  core::Pose2 reloc_from_;          // the last known robot pose, F's frame
  Phase reloc_resume_ = Phase::kSensing;  // what the reboot interrupted
  std::uint32_t reloc_failed_views_ = 0;  // of the current relocalisation
  std::uint32_t relocalisations_ = 0;
  std::uint32_t relocalisation_failures_ = 0;
  std::uint32_t robot_boots_ = 0;
  std::uint64_t boot_ = 0;            // the boot whose odometry frame the session holds; 0: none yet
  double path_recorded_m_ = 0.0;      // path_m at the last kPath / kViewDone record

  std::uint64_t models_merged_ = 0;
  std::uint32_t optimisations_ = 0;
  layout::GraphReport last_graph_;
  std::uint64_t models_streamed_ = 0;
  std::uint64_t models_tracked_ = 0;
  std::uint64_t models_gated_ = 0;
  layout::LocalModel stream_;
  core::Pose2 stream_pose_;
};

}  // namespace nbvscout::explorer
