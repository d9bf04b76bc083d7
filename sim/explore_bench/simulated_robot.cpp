#include "sim/explore_bench/simulated_robot.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <span>

#include "onboard/app/command_path.hpp"
#include "onboard/app/scan_to_link.hpp"
#include "sim/world/geometry.hpp"

namespace nbvscout::explore_bench {

namespace {

std::int64_t to_ns(double s) { return static_cast<std::int64_t>(std::llround(s * 1e9)); }

}  // namespace

SimulatedRobot::SimulatedRobot(world::DiffDriveRobot& body, world::SimulatedLaser& laser,
                               const SimulatedRobotParams& params)
    : body_(body),
      laser_(laser),
      params_(params),
      power_on_(body.pose()),
      fitter_(std::make_unique<fit::ScanFitter>(params.fit)),
      scan_(std::make_unique<sensor_server::ServedScan>()),
      model_(std::make_unique<link::LocalModel>()),
      field_scan_(std::make_unique<core::Scan>()),
      field_points_(core::kMaxBeams) {
  static_cast<void>(field_.configure(safety::ProtectiveFieldParams{params.robot_radius_m, params.base.max_linear_accel_mps2,
                                                                   params.protective_margin_m}));
  follower_.configure(params_.base);
  limiter_.configure(params_.base);
  view_.configure(params_.view_settle_s, params_.view_scan_timeout_s);
  status_every_ = static_cast<std::uint64_t>(std::max<long long>(1, std::llround(params_.status_period_s / params_.control_period_s)));
  for (core::Scan* s : {&scan_->raw.scan, field_scan_.get()}) {
    s->count = params_.beams;
    s->angle_min = static_cast<float>(-0.5 * params_.fov_rad);
    s->angle_increment = static_cast<float>(params_.fov_rad / static_cast<double>(params_.beams - 1));
  }
}

void SimulatedRobot::cast(core::Scan& s) {
  const core::Pose2 sensor = world::compose(body_.pose(), params_.sensor_mount);
  s.stamp_s = time_s();
  laser_.cast_regular(sensor, s.angle_min, s.angle_increment, std::span<float>(s.range.data(), s.count));
}

void SimulatedRobot::check_field() {
  cast(*field_scan_);
  field_count_ = safety::to_robot_frame(*field_scan_, params_.sensor_mount, field_points_);
  const base::Twist2D twist = limiter_.output();
  const safety::FieldCheck c = field_.check(std::span<const core::Vec2>(field_points_.data(), field_count_), twist,
                                            twist, params_.field_latency_s);
  if (!c.blocked || protective_stop_) return;
  protective_stop_ = true;
  stop_command_id_ = last_motion_command_id_;
  ++protective_stops_;
  view_.cancel();
  follower_.cancel();  // the limiter brakes to rest
}

bool SimulatedRobot::release_protective_stop(const link::Command& c) {
  // As OnboardLoop::release_protective_stop, on a fresh scan.
  if (c.command_id == stop_command_id_) return false;
  cast(*field_scan_);
  field_count_ = safety::to_robot_frame(*field_scan_, params_.sensor_mount, field_points_);
  const std::span<const core::Vec2> points(field_points_.data(), field_count_);
  app::CommandPath storage{};
  const safety::FieldCheck check =
      field_.check_release(points, app::command_path(c, storage), odometry(),
                           params_.base.follower.position_tolerance_m, params_.base.follower.cruise_speed_mps,
                           params_.field_latency_s);
  if (check.blocked) return false;
  protective_stop_ = false;
  return true;
}

core::Pose2 SimulatedRobot::odometry() const noexcept { return odometry_; }

core::Pose2 SimulatedRobot::true_odometry() const noexcept {
  // As the onboard odometry: the heading is integrated, never wrapped.
  const core::Pose2& p = body_.pose();
  const double dx = p.x - power_on_.x;
  const double dy = p.y - power_on_.y;
  const double c = std::cos(power_on_.theta);
  const double s = std::sin(power_on_.theta);
  return {c * dx + s * dy, -s * dx + c * dy, p.theta - power_on_.theta};
}

bool SimulatedRobot::at_rest() const noexcept { return !follower_.active() && limiter_.stopped(); }

void SimulatedRobot::command(const link::Command& c) {
  const bool moves = link::is_motion(c.kind) && c.kind != link::CommandKind::kStop;
  if (moves && protective_stop_ && !release_protective_stop(c)) {
    ++protective_refusals_;
    return;
  }
  bool accepted = true;
  switch (c.kind) {
    case link::CommandKind::kStop:
      view_.cancel();
      follower_.cancel();
      stopped_by_command_ = true;
      break;
    case link::CommandKind::kWaypointPath: {
      view_.cancel();
      app::CommandPath storage{};
      accepted = follower_.follow(app::command_path(c, storage), std::nullopt, odometry()) ==
                 base::PathFollower::LoadResult::kOk;
      break;
    }
    case link::CommandKind::kRotate:
      view_.cancel();
      accepted = follower_.rotate_by(c.angle_rad, odometry()) == base::PathFollower::LoadResult::kOk;
      break;
    case link::CommandKind::kView360:
      view_.start(to_ns(time_s()));
      break;
    case link::CommandKind::kSetContinuous:
      continuous_ = c.continuous;
      break;
    case link::CommandKind::kSetSpeedMode:
      if (c.scans_per_s > 0) stream_period_s_ = 1.0 / static_cast<double>(c.scans_per_s);
      break;
    default:
      break;  // other sensor modes do not change what is simulated
  }
  if (accepted && moves) {
    stopped_by_command_ = false;
    watchdog_tripped_ = false;
    last_motion_s_ = time_s();
    last_motion_command_id_ = c.command_id;
  }
}

void SimulatedRobot::take_scan(RobotOutput& out, bool view) {
  core::Scan& s = scan_->raw.scan;
  cast(s);
  scan_->raw.stamp_ns = to_ns(time_s());
  fitter_->fit(s, scan_->fit);
  scan_->fitted = true;
  static_cast<void>(app::to_local_model(*scan_, odometry(), params_.sensing,
                                        view ? view_.scanning_stop() : std::uint8_t{0}, *model_));
  model_->model_seq = ++model_seq_;
  out.models.push_back(*model_);
  if (view) view_.scan_sent();
}

link::RobotState SimulatedRobot::state() const noexcept {
  if (faulted()) return link::RobotState::kFault;
  if (view_.active()) return link::RobotState::kSensing;
  if (!at_rest()) {
    const base::PathFollower::Phase p = follower_.phase();
    return p == base::PathFollower::Phase::kRotating || p == base::PathFollower::Phase::kFinalRotation
               ? link::RobotState::kRotating
               : link::RobotState::kMoving;
  }
  if (stopped_by_command_ || watchdog_tripped_ || protective_stop_) return link::RobotState::kStopped;
  return link::RobotState::kIdle;
}

void SimulatedRobot::step(RobotOutput& out) {
  const double dt = params_.control_period_s;
  ++cycles_;
  const double now = time_s();
  // The motion watchdog; a 360 deg view is the robot's own sequence and keeps itself alive.
  if (view_.active()) last_motion_s_ = now;
  if (follower_.active() && now - last_motion_s_ > params_.command_timeout_s) {
    follower_.cancel();
    watchdog_tripped_ = true;
  }
  const app::View360::Request r = view_.on_cycle(to_ns(now), at_rest());
  if (r.take_scan) take_scan(out, true);
  if (continuous_ && !view_.active() && now >= next_stream_s_) {
    next_stream_s_ += stream_period_s_;
    if (next_stream_s_ < now) next_stream_s_ = now + stream_period_s_;
    take_scan(out, false);
  }
  if (r.rotate && follower_.rotate_by(app::View360::kStepRad, odometry()) != base::PathFollower::LoadResult::kOk) {
    view_.rotation_refused();
  }
  // The protective field, on every scan while the base moves.
  if (params_.protective_stop && now >= next_field_scan_s_) {
    next_field_scan_s_ += params_.scan_period_s;
    if (next_field_scan_s_ < now) next_field_scan_s_ = now + params_.scan_period_s;
    if (!at_rest()) check_field();
  }
  base::Twist2D target{};
  if (follower_.active()) target = follower_.update(odometry());
  const base::Twist2D twist = limiter_.apply(target, dt);
  if (twist.v != 0.0 || twist.w != 0.0) {
    switch (body_.step(twist.v, twist.w, dt)) {
      case world::MoveStatus::kMoved:
        break;
      case world::MoveStatus::kCollision:
        // The drives fault on the wall (following error): the base stops at
        // once and reports the fault until the controller has reset it.
        fault_until_s_ = now + params_.fault_reset_s;
        follower_.cancel();
        view_.cancel();
        limiter_.reset();
        break;
      case world::MoveStatus::kBadCommand:
        break;
    }
  }
  // Odometry integrates the true increment as the encoders read it.
  const core::Pose2 truth = true_odometry();
  if (params_.odometry_scale_error == 0.0 && params_.odometry_turn_error == 0.0 &&
      params_.odometry_drift_rad_per_m == 0.0) {
    odometry_ = truth;
  } else {
    const core::Pose2 d = last_truth_.between(truth);
    const double turn = core::wrap_angle(truth.theta - last_truth_.theta);
    const double s = 1.0 + params_.odometry_scale_error;
    const core::Vec2 t = odometry_.rotate(core::Vec2{s * d.x, s * d.y});
    odometry_ = core::Pose2{odometry_.x + t.x, odometry_.y + t.y,
                            odometry_.theta + (1.0 + params_.odometry_turn_error) * turn +
                                params_.odometry_drift_rad_per_m * std::hypot(d.x, d.y)};
  }
  last_truth_ = truth;
  if (cycles_ % status_every_ == 0) {
    link::Status st;
    st.stamp_s = now;
    st.odometry = odometry();
    st.speed_m_s = limiter_.output().v;
    st.turn_rate_rad_s = limiter_.output().w;
    st.state = state();
    if (faulted()) st.faults |= link::fault::kBaseFault;
    if (watchdog_tripped_) st.faults |= link::fault::kMotionWatchdog;
    if (protective_stop_) st.faults |= link::fault::kProtectiveStop;
    out.statuses.push_back(st);
  }
}

}  // namespace nbvscout::explore_bench
