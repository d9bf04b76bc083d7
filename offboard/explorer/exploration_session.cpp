#include "offboard/explorer/exploration_session.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numbers>
#include <utility>

#include "offboard/layout/pose_fusion.hpp"

namespace nbvscout::explorer {

const char* describe(Phase p) noexcept {
  switch (p) {
    case Phase::kWaitingForRobot:
      return "waiting-for-robot";
    case Phase::kSensing:
      return "sensing";
    case Phase::kPlanning:
      return "planning";
    case Phase::kDriving:
      return "driving";
    case Phase::kRelocalising:
      return "relocalising";
    case Phase::kPaused:
      return "paused";
    case Phase::kComplete:
      return "complete";
    case Phase::kStopped:
      return "stopped";
  }
  return "unknown";
}

namespace {

// The layout's alignment parameters opened up for a search with no
// odometry prior: any heading, the window around the last known pose, no
// pull towards the prior, and many more hypotheses.
layout::AlignParams relocalisation_params(const layout::AlignParams& base, const ExplorerParams& p) {
  layout::AlignParams a = base;
  a.rotation_gate_rad = std::numbers::pi;
  a.translation_gate_m = p.relocalise_window_m;
  a.prior_weight_m = 0.0;
  a.samples = std::max<std::uint32_t>(a.samples, 400);
  a.single_segments = std::max<std::uint32_t>(a.single_segments, 8);
  a.max_hypotheses = std::max<std::uint32_t>(a.max_hypotheses, 20000);
  a.keep_hypotheses = std::max<std::uint16_t>(a.keep_hypotheses, 24);
  return a;
}

constexpr std::size_t kRelocalisationViews = 16;  // merged views nearest the last known pose

}  // namespace

ExplorationSession::ExplorationSession(const ExplorerParams& params, const layout::LayoutParams& layout,
                                       const nbv::PlannerParams& planner)
    : params_(params),
      planner_params_(planner),
      builder_(layout),
      planner_(planner),
      frontier_(planner, planner.strategy == nbv::Strategy::kExploreLite ? nbv::FrontierStrategy::kExploreLite
                                                                         : nbv::FrontierStrategy::kNearest),
      relocaliser_(relocalisation_params(layout.align, params)),
      continuous_(params.track_while_driving) {}

bool ExplorationSession::relocalising() const noexcept {
  return phase_ == Phase::kRelocalising || (phase_ == Phase::kWaitingForRobot && resume_phase_ == Phase::kRelocalising);
}

Phase ExplorationSession::phase() const noexcept {
  if (paused_ && !finished()) return Phase::kPaused;
  if (!connected_ && !finished()) return Phase::kWaitingForRobot;
  return phase_;
}

core::Pose2 ExplorationSession::sensor_pose(const core::Pose2& robot) const noexcept {
  return robot.compose(params_.sensor_mount);
}

core::Pose2 ExplorationSession::to_odometry() const noexcept {
  if (!have_frame_) return {};
  return odom_sensor_.compose(estimate_.inverse());
}

core::Pose2 ExplorationSession::robot_pose() const noexcept {
  if (relocalising()) return reloc_from_;
  if (have_status_) return to_odometry().inverse().compose(status_odom_);
  return estimate_.compose(params_.sensor_mount.inverse());
}

core::Vec2 ExplorationSession::robot_position() const noexcept { return robot_pose().translation(); }

std::vector<core::Vec2> ExplorationSession::path() const {
  std::vector<core::Vec2> out;
  const core::Pose2 back = to_odometry().inverse();
  for (const core::Vec2& w : path_odom_) out.push_back(back.apply(w));
  return out;
}

void ExplorationSession::emit(Output& out, const link::Command& c) const {
  if (connected_) out.commands.push_back(c);
}

void ExplorationSession::command(Output& out, link::CommandKind kind) const {
  link::Command c;
  c.kind = kind;
  if (kind == link::CommandKind::kView360) c.rate_rad_s = params_.view_rate_rad_s;
  emit(out, c);
}

void ExplorationSession::on_connected(double t, std::uint64_t robot_boot_id, Output& out) {
  connected_ = true;
  if (robot_boot_id != 0 && robot_boot_id != boot_) robot_boot(robot_boot_id, out);
  link::Command c;
  c.kind = link::CommandKind::kSetContinuous;
  c.continuous = continuous_;
  emit(out, c);
  if (continuous_) {
    link::Command s;
    s.kind = link::CommandKind::kSetSpeedMode;
    s.scans_per_s = 5;
    emit(out, s);
  }
  if (finished()) {
    command(out, link::CommandKind::kStop);
    return;
  }
  if (phase_ == Phase::kWaitingForRobot) phase_ = resume_phase_;
  resume(t, out);
}

void ExplorationSession::on_disconnected(double, Output&) { connected_ = false; }

void ExplorationSession::robot_boot(std::uint64_t boot, Output& out) {
  // The first boot only names the frame; a later one voids it, and the
  // robot must be found again if there is a layout to find it in.
  const bool relocalise = boot_ != 0 && have_frame_ && !finished();
  SessionRecord rec;
  rec.kind = SessionRecordKind::kRobotBoot;
  rec.robot_boot_id = boot;
  rec.relocalise = relocalise;
  rec.pose = robot_pose();  // from the old frame's last Status, before it is voided
  out.records.push_back(rec);
  ++robot_boots_;
  const bool first = boot_ == 0;
  boot_ = boot;
  if (first) return;
  have_status_ = false;
  path_odom_.clear();
  if (!relocalise) return;
  begin_relocalisation(phase_ == Phase::kWaitingForRobot ? resume_phase_ : phase_, rec.pose);
  phase_ = Phase::kRelocalising;
  message_ = "the robot restarted (new boot): relocalising before any motion";
}

void ExplorationSession::begin_relocalisation(Phase interrupted, const core::Pose2& last_known) {
  // A boot during a relocalisation keeps the first one's pose and phase.
  if (interrupted != Phase::kRelocalising) {
    reloc_from_ = last_known;
    reloc_resume_ = interrupted;
  }
  reloc_failed_views_ = 0;
  held_.clear();
}

void ExplorationSession::start_relocalisation_view(double t, Output& out) {
  phase_ = Phase::kRelocalising;
  held_.clear();
  view_started_t_ = t;
  if (!paused_) command(out, link::CommandKind::kView360);
}

void ExplorationSession::resume(double t, Output& out) {
  if (paused_) {
    command(out, link::CommandKind::kStop);
    return;
  }
  switch (phase_) {
    case Phase::kSensing:
      enter_sensing(t, out);
      break;
    case Phase::kPlanning:
      if (!robot_fault_) plan(t, robot_position(), out);
      break;
    case Phase::kDriving:
      goal_started_t_ = t;
      path_sent_t_ = t;
      if (!path_pending_) send_path(t, out);
      break;
    case Phase::kRelocalising:
      start_relocalisation_view(t, out);
      break;
    default:
      break;
  }
}

void ExplorationSession::enter_sensing(double t, Output& out) {
  phase_ = Phase::kSensing;
  stops_ = 0;
  view_started_t_ = t;
  goal_.reset();
  path_odom_.clear();
  if (!paused_) command(out, link::CommandKind::kView360);
}

void ExplorationSession::on_model(double t, const ModelEvent& m, Output& out) {
  if (m.local == nullptr) return;
  if (m.robot_boot_id != 0 && boot_ != 0 && m.robot_boot_id != boot_) {
    message_ = "model " + std::to_string(m.model_seq) + " of an earlier robot boot left out";
    return;
  }
  const core::Pose2 sensor_odom = sensor_pose(m.odometry);
  if (m.view_stop == 0) {
    ++models_streamed_;
    if (relocalising()) return;  // no frame to show it in yet
    stream_ = *m.local;
    if (params_.track_while_driving && phase_ == Phase::kDriving && have_frame_) track(*m.local, sensor_odom);
    stream_pose_ = to_odometry().inverse().compose(sensor_odom);
    return;
  }
  if (relocalising()) {
    if (m.view_stop > 4) return;
    held_.push_back(HeldStop{m.model_seq, m.view_stop, m.odometry, *m.local});
    if (m.view_stop == 4) relocalise(t, out);
    return;
  }
  const core::Pose2 prior = have_frame_ ? estimate_.compose(odom_sensor_.between(sensor_odom)) : sensor_odom;
  // Before the first connection only replay's left-over model arrives here:
  // it belongs to the view the journal was taking.
  const bool sensing = phase_ == Phase::kSensing || (phase_ == Phase::kWaitingForRobot && resume_phase_ == Phase::kSensing);
  const bool after_stop = sensing && m.view_stop >= 2 && m.view_stop <= 4 && (stops_ & (1U << (m.view_stop - 2U))) != 0;
  merge_stop(m, prior, have_frame_, after_stop, out);
  if (!sensing || m.view_stop > 4) return;
  stops_ = static_cast<std::uint8_t>(stops_ | (1U << (m.view_stop - 1U)));
  if (m.view_stop == 4) view_done(t, out);
}

void ExplorationSession::merge_stop(const ModelEvent& m, const core::Pose2& prior, bool align, bool turned_in_place,
                                    Output& out) {
  const layout::StepReport r =
      builder_.add_at(*m.local, prior, align, turned_in_place ? params_.view_turn_translation_sigma_m : 0.0);
  have_frame_ = true;
  estimate_ = r.alignment.pose;
  odom_sensor_ = sensor_pose(m.odometry);
  reset_covariance();
  if (r.merged) ++models_merged_;
  SessionRecord rec;
  rec.kind = SessionRecordKind::kModel;
  rec.model_seq = m.model_seq;
  rec.view_stop = m.view_stop;
  rec.estimate = estimate_;
  rec.merged = r.merged;
  rec.reliable = r.alignment.reliable;
  rec.edges = r.edges;
  out.records.push_back(rec);
  if (!r.alignment.reliable) message_ = "view stop " + std::to_string(m.view_stop) + ": alignment unreliable";
}

void ExplorationSession::track(const layout::LocalModel& local, const core::Pose2& sensor_odom) {
  const core::Pose2 step = odom_sensor_.between(sensor_odom);
  const core::Pose2 prior = estimate_.compose(step);
  const layout::AlignmentResult a = builder_.align_only(local, prior);
  if (!a.reliable || a.quality < params_.track_min_quality) return;
  // The estimate's covariance grows with the odometry since the last fix;
  // the alignment's information (none along a degenerate direction) is
  // fused with it, so a scan that fixes its rotation poorly moves it little.
  const double d = std::hypot(step.x, step.y);
  const double st = params_.track_sigma_per_m * d;
  const double sr = params_.track_sigma_rad_per_m * d + params_.track_sigma_rad_per_rad * std::abs(step.theta);
  Eigen::Matrix3d prior_covariance = covariance_;
  prior_covariance(0, 0) += st * st;
  prior_covariance(1, 1) += st * st;
  prior_covariance(2, 2) += sr * sr;
  // The innovation's chi-square over the directions the lines fix (a wrong
  // wall associated, a copy of a wall a few centimetres off, is far outside).
  const layout::PoseFusion fusion = layout::PoseFusion::fuse(prior, prior_covariance, a.pose, a.information);
  if (!(fusion.chi2 <= params_.track_gate_chi2)) {
    ++models_gated_;
    return;
  }
  const core::Pose2 fused = fusion.apply(prior);
  builder_.move_estimate(prior, fused);
  covariance_ = fusion.covariance;
  ++models_tracked_;
  // The remaining path and the goal stay where they are in F; their
  // odometry-frame copies follow the new transform.
  const core::Pose2 from_odometry = to_odometry().inverse();
  estimate_ = fused;
  odom_sensor_ = sensor_odom;
  const core::Pose2 to = to_odometry().compose(from_odometry);
  for (core::Vec2& w : path_odom_) w = to.apply(w);
  goal_odom_ = to.apply(goal_odom_);
}

void ExplorationSession::reset_covariance() {
  covariance_ = Eigen::Matrix3d::Zero();
  covariance_(0, 0) = params_.track_sigma_m * params_.track_sigma_m;
  covariance_(1, 1) = covariance_(0, 0);
  covariance_(2, 2) = params_.track_sigma_rad * params_.track_sigma_rad;
}

void ExplorationSession::optimise_graph(Output& out) {
  if (!builder_.optimisation_due()) return;
  const layout::GraphReport g = builder_.optimise(true);
  if (!g.solve.ok) {
    message_ = "pose graph optimisation failed (" + g.solve.message + "): the views stay where they were";
    return;
  }
  ++optimisations_;
  last_graph_ = g;
  estimate_ = builder_.estimate();
  reset_covariance();
  SessionRecord rec;
  rec.kind = SessionRecordKind::kGraph;
  rec.poses.assign(builder_.graph().poses().begin(), builder_.graph().poses().end());
  rec.count = static_cast<std::uint32_t>(g.loops);
  rec.shift_m = g.max_shift_m;
  out.records.push_back(rec);
}

void ExplorationSession::relocalise(double t, Output& out) {
  // The held stops as one 360 deg local model in the first stop's sensor frame.
  const core::Pose2 s1 = sensor_pose(held_.front().odometry);
  layout::LocalModel view;
  view.stamp_s = held_.back().local.stamp_s;
  for (const HeldStop& h : held_) {
    const core::Pose2 rel = s1.between(sensor_pose(h.odometry));
    for (layout::LocalSegment seg : h.local.segments) {
      seg.a = rel.apply(seg.a);
      seg.b = rel.apply(seg.b);
      view.segments.push_back(seg);
    }
    for (layout::SurfacePoint p : h.local.points) {
      p.p = rel.apply(p.p);
      p.tangent = rel.rotate(p.tangent);
      view.points.push_back(p);
    }
  }
  // The reference: the merged views nearest the last known pose.
  const std::vector<layout::MergedView>& views = builder_.model().views;
  std::vector<std::pair<double, std::size_t>> nearest;
  for (std::size_t i = 0; i < views.size(); ++i) {
    nearest.emplace_back(core::norm(views[i].pose.translation() - reloc_from_.translation()), i);
  }
  const std::size_t n = std::min(kRelocalisationViews, nearest.size());
  std::partial_sort(nearest.begin(), nearest.begin() + static_cast<std::ptrdiff_t>(n), nearest.end());
  reference_.clear();
  for (std::size_t k = 0; k < n; ++k) views[nearest[k].second].append_world_segments(reference_);
  relocaliser_.set_model(reference_);
  // The search's centre: the robot where it was last known, since the new
  // odometry frame's origin is where the robot stood at power-on.
  const layout::AlignmentResult a = relocaliser_.align(view, reloc_from_.compose(s1));
  const bool ok = a.reliable && a.quality >= params_.relocalise_min_quality;
  if (!ok) {
    ++relocalisation_failures_;
    ++reloc_failed_views_;
    const std::string why = a.reliable ? "quality below explorer.relocalise_min_quality" : std::string(a.reason);
    SessionRecord rec;
    rec.kind = SessionRecordKind::kRelocalisationFailed;
    rec.count = relocalisation_failures_;
    rec.quality = a.quality;
    rec.reason = why;
    out.records.push_back(rec);
    held_.clear();
    if (reloc_failed_views_ >= params_.relocalise_attempts) {
      complete("relocalisation failed: " + std::to_string(reloc_failed_views_) + " views did not align (" + why + ")",
               out);
      return;
    }
    message_ = "relocalisation failed (" + why + ", quality " + std::to_string(a.quality) + "): another 360 deg view";
    start_relocalisation_view(t, out);
    return;
  }
  // Found: each stop merged from the pose found (and aligned once more),
  // with no odometry edge across the reboot.
  const std::vector<HeldStop> stops = std::move(held_);
  held_.clear();
  builder_.break_odometry();
  for (std::size_t k = 0; k < stops.size(); ++k) {
    const HeldStop& h = stops[k];
    const core::Pose2 prior = a.pose.compose(s1.between(sensor_pose(h.odometry)));
    merge_stop(ModelEvent{h.model_seq, h.view_stop, h.odometry, &h.local, boot_}, prior, true, k > 0, out);
  }
  ++relocalisations_;
  reloc_failed_views_ = 0;
  const core::Vec2 at = estimate_.compose(params_.sensor_mount.inverse()).translation();
  SessionRecord rec;
  rec.kind = SessionRecordKind::kRelocalised;
  rec.count = relocalisations_;
  rec.point = at;
  rec.quality = a.quality;
  out.records.push_back(rec);
  message_ = "relocalised after the robot restarted (quality " + std::to_string(a.quality) + ")";
  const Phase resume = reloc_resume_;
  switch (resume) {
    case Phase::kSensing:
      phase_ = Phase::kSensing;
      view_done(t, out);  // the relocalisation view is this position's view
      return;
    case Phase::kDriving:
      if (goal_) {
        phase_ = Phase::kDriving;
        path_pending_ = true;  // a new path from where the robot is, at its first Status
        goal_started_t_ = t;
        path_sent_t_ = t;
        return;
      }
      break;
    default:
      break;
  }
  phase_ = Phase::kPlanning;
  if (!robot_fault_ && !paused_) plan(t, robot_position(), out);
}

void ExplorationSession::view_done(double t, Output& out) {
  optimise_graph(out);
  ++views_;
  const core::Vec2 at = estimate_.compose(params_.sensor_mount.inverse()).translation();
  visited_.push_back(at);
  avoid_.push_back(at);
  SessionRecord rec;
  rec.kind = SessionRecordKind::kViewDone;
  rec.point = at;
  rec.views = views_;
  rec.path_m = path_m_;
  out.records.push_back(rec);
  path_recorded_m_ = path_m_;
  const layout::TerminationReport term = builder_.model().region.termination(planner_params_.max_free_edge_m);
  out.views_done.push_back(ViewDone{views_, at, path_m_, term.free_edges_over, term.longest_free_edge_m});
  phase_ = Phase::kPlanning;
  plan(t, at, out);
}

void ExplorationSession::plan(double t, core::Vec2 from, Output& out) {
  phase_ = Phase::kPlanning;
  if (views_ >= params_.max_views) {
    complete("max-views", out);
    return;
  }
  const auto t0 = std::chrono::steady_clock::now();
  const core::Vec2 robot = from;
  from = clear_of_small_objects(robot);
  nbv::Plan p;
  if (planner_params_.strategy == nbv::Strategy::kNbv) {
    nbv::NbvPlanner::walls(builder_.model(), walls_);
    sensed_from_.clear();
    const std::vector<layout::MergedView>& views = builder_.model().views;
    for (const layout::MergedView& v : views) {
      sensed_from_.push_back(v.pose.compose(params_.sensor_mount.inverse()).translation());
    }
    for (const core::Vec2 d : driven_places()) sensed_from_.push_back(d);
    p = planner_.plan(builder_.model().region, from, avoid_, walls_, sensed_from_);
  } else {
    p = frontier_.plan(builder_.model().region, from, avoid_);
  }
  last_plan_s_ = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  ++plans_;
  closed_edges_ = std::move(p.closed);
  if (p.status == nbv::PlanStatus::kComplete) {
    complete("complete", out);
    if (!closed_edges_.empty()) {
      message_ += " (" + std::to_string(closed_edges_.size()) + " free edges closed: unobservable, or no view adds the minimum area)";
    }
    return;
  }
  if (p.status != nbv::PlanStatus::kGoal) {
    complete(nbv::describe(p.status), out);
    return;
  }
  if (from != robot) p.path.insert(p.path.begin(), robot);
  start_goal(t, p.goal, p.path, false, out);
}

std::vector<core::Vec2> ExplorationSession::driven_places() const {
  const std::vector<layout::MergedView>& views = builder_.model().views;
  std::vector<core::Vec2> out;
  for (const DrivenPlace& d : driven_) {
    if (d.view < views.size()) out.push_back(views[d.view].pose.apply(d.at));
  }
  return out;
}

void ExplorationSession::keep_driven_place() {
  const std::vector<layout::MergedView>& views = builder_.model().views;
  const double step_m = planner_params_.path.robot_radius_m + planner_params_.path.clearance_m;
  if (views.empty() || !have_frame_ || path_m_ - driven_mark_m_ < step_m) return;
  driven_mark_m_ = path_m_;
  driven_.push_back(DrivenPlace{views.size() - 1, views.back().pose.inverse().apply(robot_position())});
}

core::Vec2 ExplorationSession::clear_of_small_objects(core::Vec2 robot) const {
  const nbv::PathParams& path = planner_params_.path;
  const layout::SafeRegion& f = builder_.model().region;
  for (const layout::SmallObject& o : builder_.model().small_objects.objects()) {
    const core::Vec2 away = robot - o.centre;
    const double d = core::norm(away);
    if (d <= 0.0 || d - o.radius_m >= path.robot_radius_m + 0.5 * path.clearance_m) continue;
    const core::Vec2 to = o.centre + ((o.radius_m + path.robot_radius_m + path.clearance_m) / d) * away;
    if (f.contains(to) && f.contains(0.5 * (robot + to))) return to;
  }
  return robot;
}

void ExplorationSession::start_goal(double t, core::Vec2 goal, const std::vector<core::Vec2>& path, bool user,
                                    Output& out) {
  SessionRecord rec;
  rec.kind = SessionRecordKind::kGoal;
  rec.point = goal;
  rec.user = user;
  out.records.push_back(rec);
  phase_ = Phase::kDriving;
  goal_ = goal;
  const core::Pose2 to = to_odometry();
  goal_odom_ = to.apply(goal);
  path_odom_.clear();
  for (std::size_t i = 1; i < path.size(); ++i) path_odom_.push_back(to.apply(path[i]));
  if (path_odom_.empty()) path_odom_.push_back(goal_odom_);
  set_budget();
  path_pending_ = false;
  goal_started_t_ = t;
  path_sent_t_ = t;
  message_ = user ? "driving to the user's goal" : "driving to the next best view";
  send_path(t, out);
}

void ExplorationSession::set_budget() {
  double length = 0.0;
  core::Vec2 from = have_status_ ? status_odom_.translation() : path_odom_.front();
  for (const core::Vec2& w : path_odom_) {
    length += core::norm(w - from);
    from = w;
  }
  goal_budget_s_ = params_.goal_timeout_s + 2.0 * length / params_.cruise_speed_m_s;
}

void ExplorationSession::drop_passed_waypoints() {
  if (!have_status_) return;
  const core::Vec2 at = status_odom_.translation();
  while (path_odom_.size() > 1 && core::norm(path_odom_.front() - at) < params_.waypoint_pass_m) {
    path_odom_.erase(path_odom_.begin());
  }
}

void ExplorationSession::send_path(double t, Output& out) {
  last_send_t_ = t;
  if (paused_ || path_odom_.empty()) return;
  drop_passed_waypoints();
  link::Command c;
  c.kind = link::CommandKind::kWaypointPath;
  const std::size_t n = std::min(path_odom_.size(), link::kMaxWaypoints);
  for (std::size_t i = 0; i < n; ++i) {
    c.waypoints[i] = link::Waypoint{path_odom_[i].x, path_odom_[i].y, params_.cruise_speed_m_s};
  }
  c.waypoint_count = static_cast<std::uint8_t>(n);
  emit(out, c);
}

void ExplorationSession::fail_goal(double t, const std::string& why, Output& out, bool look_again) {
  if (goal_) {
    SessionRecord rec;
    rec.kind = SessionRecordKind::kGoalFailed;
    rec.point = *goal_;
    rec.reason = why;
    out.records.push_back(rec);
    failed_.push_back(*goal_);
    avoid_.push_back(*goal_);
  }
  message_ = "goal given up: " + why;
  goal_.reset();
  path_odom_.clear();
  command(out, link::CommandKind::kStop);
  if (++failed_in_row_ >= params_.max_failed_in_row) {
    complete("stuck: " + std::to_string(failed_in_row_) + " goals given up in a row", out);
    return;
  }
  if (look_again) {
    // The robot's own laser saw the path blocked where the layout says it
    // is clear: the layout (or the robot's place in it) is off here. A new
    // 360 deg view from where the robot stands is aligned and merged before
    // the next plan, instead of planning again on the same model.
    enter_sensing(t, out);
    return;
  }
  phase_ = Phase::kPlanning;
  if (!robot_fault_) plan(t, robot_position(), out);
}

void ExplorationSession::complete(const std::string& reason, Output& out) {
  phase_ = Phase::kComplete;
  stop_reason_ = reason;
  message_ = "exploration ended: " + reason;
  goal_.reset();
  path_odom_.clear();
  SessionRecord rec;
  rec.kind = SessionRecordKind::kComplete;
  rec.reason = reason;
  out.records.push_back(rec);
  // Nothing more to track or show: the robot stops streaming, and stops.
  if (continuous_) {
    continuous_ = false;
    link::Command c;
    c.kind = link::CommandKind::kSetContinuous;
    c.continuous = false;
    emit(out, c);
  }
  command(out, link::CommandKind::kStop);
}

void ExplorationSession::stop(Output& out) {
  const bool was_connected = connected_;
  connected_ = true;  // kStop goes out if the link can take it at all
  command(out, link::CommandKind::kStop);
  connected_ = was_connected;
  if (!finished()) {
    phase_ = Phase::kStopped;
    stop_reason_ = "stopped";
  }
}

void ExplorationSession::on_status(double t, const StatusEvent& s, Output& out) {
  if (have_status_) path_m_ += core::norm(s.odometry.translation() - status_odom_.translation());
  status_odom_ = s.odometry;
  have_status_ = true;
  if (path_m_ - path_recorded_m_ >= params_.path_record_m) {
    SessionRecord rec;
    rec.kind = SessionRecordKind::kPath;
    rec.path_m = path_m_;
    rec.robot_boot_id = boot_;
    rec.pose = status_odom_;
    out.records.push_back(rec);
    path_recorded_m_ = path_m_;
  }
  robot_fault_ = s.state == link::RobotState::kFault;
  protective_stop_ = (s.faults & link::fault::kProtectiveStop) != 0;
  if (phase_ == Phase::kPlanning && !robot_fault_ && !paused_ && connected_) {
    plan(t, robot_position(), out);  // a fault held the plan back
    return;
  }
  if (phase_ != Phase::kDriving || paused_ || !connected_ || !goal_) return;
  keep_driven_place();
  drop_passed_waypoints();  // on every status, however briefly the robot stands at a corner
  if (path_pending_) {
    nbv::FreeSpaceGraph& graph = planner_.graph();
    graph.build(builder_.model().region, robot_position());
    const std::vector<core::Vec2> p = graph.path_to(*goal_);
    if (p.empty()) {
      fail_goal(t, "no path from where the robot is", out);
      return;
    }
    const core::Vec2 g = *goal_;
    const core::Pose2 to = to_odometry();
    goal_odom_ = to.apply(g);
    path_odom_.clear();
    for (std::size_t i = 1; i < p.size(); ++i) path_odom_.push_back(to.apply(p[i]));
    if (path_odom_.empty()) path_odom_.push_back(goal_odom_);
    set_budget();
    path_pending_ = false;
    send_path(t, out);
  }
  if (core::norm(s.odometry.translation() - goal_odom_) < params_.arrival_tolerance_m) {
    failed_in_row_ = 0;
    SessionRecord rec;
    rec.kind = SessionRecordKind::kArrived;
    rec.point = *goal_;
    out.records.push_back(rec);
    enter_sensing(t, out);
    return;
  }
  if ((s.state == link::RobotState::kStopped || s.state == link::RobotState::kFault) &&
      t - path_sent_t_ >= params_.stop_grace_s) {
    if ((s.faults & link::fault::kProtectiveStop) != 0) {
      fail_goal(t, "protective stop: the robot's laser saw the path blocked", out, true);
      return;
    }
    fail_goal(t, s.state == link::RobotState::kFault ? "the robot reported a fault" : "the robot stopped", out);
  }
}

void ExplorationSession::on_tick(double t, Output& out) {
  if (paused_ || !connected_ || finished()) return;
  if (phase_ == Phase::kDriving && !path_pending_) {
    if (t - goal_started_t_ > goal_budget_s_) {
      fail_goal(t, "timeout", out);
      return;
    }
    if (t - last_send_t_ >= params_.resend_period_s) send_path(t, out);
  } else if (phase_ == Phase::kSensing && t - view_started_t_ > params_.view_timeout_s) {
    if (protective_stop_) {
      // The robot did not turn under the protective stop (the release was
      // refused, or the stop engaged again). Counted as a goal given up, so
      // that a robot wedged somewhere ends the run as stuck.
      if (++failed_in_row_ >= params_.max_failed_in_row) {
        complete("stuck: " + std::to_string(failed_in_row_) + " goals given up in a row", out);
        return;
      }
      message_ = "the 360 deg view did not finish under the protective stop: planning from here";
      phase_ = Phase::kPlanning;
      if (!robot_fault_) plan(t, robot_position(), out);
      return;
    }
    message_ = "the 360 deg view did not finish: sent again";
    enter_sensing(t, out);
  } else if (phase_ == Phase::kRelocalising && t - view_started_t_ > params_.view_timeout_s) {
    message_ = "the relocalisation view did not finish: sent again";
    start_relocalisation_view(t, out);
  }
}

void ExplorationSession::on_request(double t, const Request& r, Output& out) {
  const auto answer = [&](bool ok, std::string text) {
    out.answers.push_back(Answer{r.id, ok, text});
    message_ = std::move(text);
  };
  if (finished()) {
    answer(false, std::string("the exploration has ended (") + stop_reason_ + ")");
    return;
  }
  switch (r.kind) {
    case RequestKind::kPause:
      if (paused_) {
        answer(false, "already paused");
        return;
      }
      paused_ = true;
      command(out, link::CommandKind::kStop);
      answer(true, "paused");
      return;
    case RequestKind::kResume:
      if (!paused_) {
        answer(false, "not paused");
        return;
      }
      paused_ = false;
      answer(true, "resumed");
      if (connected_ && phase_ != Phase::kWaitingForRobot) resume(t, out);
      return;
    case RequestKind::kContinuous: {
      continuous_ = r.on;
      link::Command c;
      c.kind = link::CommandKind::kSetContinuous;
      c.continuous = r.on;
      emit(out, c);
      if (r.on) {
        link::Command s;
        s.kind = link::CommandKind::kSetSpeedMode;
        s.scans_per_s = 5;
        emit(out, s);
      }
      answer(true, r.on ? "continuous mode on (5 scans/s)" : "continuous mode off");
      return;
    }
    case RequestKind::kPlanNext:
    case RequestKind::kGoTo:
      break;
  }
  if (!have_frame_ || phase_ == Phase::kWaitingForRobot) {
    answer(false, "no model yet");
    return;
  }
  if (phase_ == Phase::kSensing) {
    answer(false, "a 360 deg view is in progress");
    return;
  }
  if (phase_ == Phase::kRelocalising) {
    answer(false, "the robot restarted: relocalising, no motion until it is found in the layout");
    return;
  }
  if (r.kind == RequestKind::kPlanNext) {
    plan(t, robot_position(), out);
    answer(phase_ == Phase::kDriving, phase_ == Phase::kDriving ? "next best view chosen" : "exploration ended: " + stop_reason_);
    return;
  }
  nbv::FreeSpaceGraph& graph = planner_.graph();
  graph.build(builder_.model().region, robot_position());
  if (!graph.safe(r.goal)) {
    answer(false, "refused: the position is outside the safe region shrunk by the robot radius");
    return;
  }
  const std::vector<core::Vec2> p = graph.path_to(r.goal);
  if (p.empty()) {
    answer(false, "refused: no path to the position inside the safe region");
    return;
  }
  start_goal(t, r.goal, p, true, out);
  answer(true, "driving to the chosen position");
}

void ExplorationSession::replay_model(const ModelEvent& m, const SessionRecord& r) {
  if (m.local == nullptr || m.view_stop == 0) return;
  if (m.robot_boot_id != 0) boot_ = m.robot_boot_id;
  layout::LocalModel empty;
  empty.stamp_s = m.local->stamp_s;
  static_cast<void>(builder_.replay_at(r.merged ? *m.local : empty, r.estimate, r.edges));
  layout::LayoutModel& model = builder_.model();
  if (!model.path.empty()) model.path.back().reliable = r.reliable;
  have_frame_ = true;
  estimate_ = r.estimate;
  odom_sensor_ = sensor_pose(m.odometry);
  if (r.merged) ++models_merged_;
  if (m.view_stop <= 4) stops_ = static_cast<std::uint8_t>(stops_ | (1U << (m.view_stop - 1U)));
}

void ExplorationSession::replay_record(const SessionRecord& r) {
  switch (r.kind) {
    case SessionRecordKind::kModel:
      break;
    case SessionRecordKind::kGoal:
      goal_ = r.point;
      path_odom_.clear();
      path_pending_ = true;
      resume_phase_ = Phase::kDriving;
      break;
    case SessionRecordKind::kGoalFailed:
      failed_.push_back(r.point);
      avoid_.push_back(r.point);
      goal_.reset();
      path_pending_ = false;
      ++failed_in_row_;
      resume_phase_ = Phase::kPlanning;
      break;
    case SessionRecordKind::kArrived:
      failed_in_row_ = 0;
      goal_.reset();
      path_pending_ = false;
      stops_ = 0;
      resume_phase_ = Phase::kSensing;
      break;
    case SessionRecordKind::kViewDone:
      views_ = r.views;
      path_m_ = r.path_m;
      path_recorded_m_ = r.path_m;
      visited_.push_back(r.point);
      avoid_.push_back(r.point);
      stops_ = 0;
      resume_phase_ = Phase::kPlanning;
      break;
    case SessionRecordKind::kComplete:
      phase_ = Phase::kComplete;
      stop_reason_ = r.reason;
      break;
    case SessionRecordKind::kRobotBoot:
      ++robot_boots_;
      boot_ = r.robot_boot_id;
      have_status_ = false;
      if (r.relocalise) {
        begin_relocalisation(resume_phase_, r.pose);
        resume_phase_ = Phase::kRelocalising;
      }
      break;
    case SessionRecordKind::kRelocalised:
      relocalisations_ = r.count;
      reloc_failed_views_ = 0;
      held_.clear();
      // As relocalise(): a goal goes on (its path made at the first Status),
      // anything else plans (after the kViewDone that follows for a view).
      resume_phase_ = reloc_resume_ == Phase::kDriving && goal_ ? Phase::kDriving : Phase::kPlanning;
      if (resume_phase_ == Phase::kDriving) path_pending_ = true;
      break;
    case SessionRecordKind::kRelocalisationFailed:
      relocalisation_failures_ = r.count;
      ++reloc_failed_views_;
      held_.clear();
      break;
    case SessionRecordKind::kPath:
      path_m_ = r.path_m;
      path_recorded_m_ = r.path_m;
      if (r.robot_boot_id == boot_) {
        status_odom_ = r.pose;
        have_status_ = true;
      }
      break;
    case SessionRecordKind::kGraph:
      if (builder_.apply_poses(r.poses)) {
        ++optimisations_;
        last_graph_.nodes = r.poses.size();
        last_graph_.loops = r.count;
        last_graph_.max_shift_m = r.shift_m;
        estimate_ = builder_.estimate();
      } else {
        message_ = "journal: a pose graph record does not match the replayed views; the views stay where they were";
      }
      break;
  }
}

}  // namespace nbvscout::explorer
