#include "onboard/base/base_controller.hpp"

#include <algorithm>
#include <cmath>

namespace nbvscout::base {

namespace cia402 = canopen::cia402;

namespace {

std::int64_t seconds_to_ns(double s) { return static_cast<std::int64_t>(std::llround(s * 1e9)); }

std::uint32_t counts_per_s2(double mps2, const DiffDriveKinematics& k) {
  return static_cast<std::uint32_t>(std::llround(std::min(mps2 * k.counts_per_metre(), 4.0e9)));
}

bool faulted(cia402::State s) { return s == cia402::State::kFault || s == cia402::State::kFaultReactionActive; }

DriveStatus drive_status(const DriveChannel& d, std::uint16_t cw, std::int32_t target) {
  DriveStatus s;
  s.node_id = d.node_id();
  s.cia402 = d.cia402_state();
  s.heartbeat = d.heartbeat().state();
  s.statusword = d.statusword();
  s.controlword = cw;
  s.position = d.position();
  s.velocity = d.velocity();
  s.target_velocity = target;
  s.operational = d.operational();
  return s;
}

}  // namespace

ConfigError BaseController::configure(const BaseConfig& config) noexcept {
  const ConfigError e = validate(config);
  if (e != ConfigError::kOk) return e;
  config_ = config;
  kinematics_.configure(config);
  limiter_.configure(config);
  follower_.configure(config);
  odometry_.configure(kinematics_, config.left.inverted, config.right.inverted);
  odometry_.reset({});
  period_ns_ = seconds_to_ns(1.0 / config.loop_rate_hz);
  command_timeout_ns_ = seconds_to_ns(config.command_timeout_s);
  nodata_ns_ = period_ns_ * static_cast<std::int64_t>(config.nodata_periods);

  DriveSetup setup;
  setup.heartbeat_ms = static_cast<std::uint16_t>(std::lround(config.heartbeat_period_s * 1000.0));
  setup.heartbeat_loss_periods = config.heartbeat_loss_periods;
  setup.sdo_timeout_ns = seconds_to_ns(config.sdo_timeout_s);
  setup.sdo_retries = config.sdo_retries;
  setup.boot_timeout_ns = seconds_to_ns(config.boot_timeout_s);
  setup.boot_retries = config.boot_retries;
  setup.profile_accel_counts = counts_per_s2(config.profile_accel_mps2, kinematics_);
  setup.quick_stop_decel_counts = counts_per_s2(config.quick_stop_decel_mps2, kinematics_);
  setup.master_node_id = config.master_node_id;
  setup.master_heartbeat_timeout_ms = static_cast<std::uint16_t>(std::lround(config.master_heartbeat_timeout_s * 1000.0));
  setup.node_id = config.left.node_id;
  left_.configure(setup);
  setup.node_id = config.right.node_id;
  right_.configure(setup);

  status_ = BaseStatus{};
  pending_.clear();
  motion_ = Motion::kNone;
  want_enabled_ = false;
  left_fault_ = right_fault_ = nodata_ = false;
  have_updated_ = false;
  started_ = false;
  left_sequence_ = right_sequence_ = 0;
  boots_seen_ = 0;
  configured_ = true;
  refresh_status();
  return ConfigError::kOk;
}

void BaseController::start(std::int64_t now_ns) noexcept {
  if (!configured_) return;
  left_.start(now_ns, pending_);
  right_.start(now_ns, pending_);
  started_ = true;
  status_.state = BaseState::kBringUp;
}

bool BaseController::cause_cleared() const noexcept {
  const bool alive = left_.heartbeat().state() == canopen::HeartbeatConsumer::State::kAlive &&
                     right_.heartbeat().state() == canopen::HeartbeatConsumer::State::kAlive;
  switch (status_.halt_reason) {
    case HaltReason::kNone:
      return true;
    case HaltReason::kHeartbeatLoss:
    case HaltReason::kDriveFault:  // the enabling sequence resets the fault
      return alive;
    case HaltReason::kBusOff:
      return alive && status_.bus != BusHealth::kBusOff && status_.state != BaseState::kReconnecting;
    case HaltReason::kNoData:
      return alive && !nodata_;
  }
  return false;
}

bool BaseController::accept_motion(std::int64_t now_ns) noexcept {
  const BaseState s = status_.state;
  const bool usable = s == BaseState::kReady || s == BaseState::kEnabling || s == BaseState::kMoving ||
                      s == BaseState::kStopping || s == BaseState::kHalted || s == BaseState::kNoData;
  if (!usable || !cause_cleared()) {
    ++status_.safety.rejected_commands;
    return false;
  }
  status_.halt_reason = HaltReason::kNone;
  want_enabled_ = true;
  last_command_ns_ = now_ns;
  return true;
}

BaseController::CommandResult BaseController::command_velocity(Twist2D twist, std::int64_t now_ns) noexcept {
  if (!std::isfinite(twist.v) || !std::isfinite(twist.w)) {
    ++status_.safety.rejected_commands;
    return CommandResult::kRejectedPath;
  }
  if (!accept_motion(now_ns)) return CommandResult::kRejectedState;
  follower_.cancel();
  velocity_target_ = twist;
  motion_ = Motion::kVelocity;
  return CommandResult::kAccepted;
}

BaseController::CommandResult BaseController::command_path(std::span<const Waypoint> path,
                                                           std::optional<double> final_heading_rad,
                                                           std::int64_t now_ns) noexcept {
  if (!accept_motion(now_ns)) return CommandResult::kRejectedState;
  if (follower_.follow(path, final_heading_rad, odometry_.pose()) != PathFollower::LoadResult::kOk) {
    ++status_.safety.rejected_commands;
    motion_ = Motion::kNone;
    return CommandResult::kRejectedPath;
  }
  motion_ = Motion::kFollower;
  return CommandResult::kAccepted;
}

BaseController::CommandResult BaseController::command_rotate(double angle_rad, std::int64_t now_ns) noexcept {
  if (!accept_motion(now_ns)) return CommandResult::kRejectedState;
  if (follower_.rotate_by(angle_rad, odometry_.pose()) != PathFollower::LoadResult::kOk) {
    ++status_.safety.rejected_commands;
    motion_ = Motion::kNone;
    return CommandResult::kRejectedPath;
  }
  motion_ = Motion::kFollower;
  return CommandResult::kAccepted;
}

void BaseController::command_stop() noexcept {
  motion_ = Motion::kNone;
  follower_.cancel();
}

void BaseController::read(const core::CanFrame& frame, std::int64_t now_ns) noexcept {
  if (!configured_) return;
  if (left_.on_frame(frame, now_ns) || right_.on_frame(frame, now_ns)) return;
  ++status_.protocol.unknown_frames;
}

void BaseController::latch(HaltReason reason) noexcept {
  // A stronger cause replaces a weaker one (no data < the rest).
  if (status_.halt_reason == HaltReason::kNone || status_.halt_reason == HaltReason::kNoData) {
    status_.halt_reason = reason;
  }
  motion_ = Motion::kNone;
  follower_.cancel();
}

void BaseController::check_safety(std::int64_t now_ns) noexcept {
  if (left_.heartbeat_lost(now_ns)) {
    ++status_.safety.heartbeat_losses;
    latch(HaltReason::kHeartbeatLoss);
  }
  if (right_.heartbeat_lost(now_ns)) {
    ++status_.safety.heartbeat_losses;
    latch(HaltReason::kHeartbeatLoss);
  }
  const bool lf = faulted(left_.cia402_state());
  const bool rf = faulted(right_.cia402_state());
  if ((lf && !left_fault_) || (rf && !right_fault_)) {
    status_.safety.drive_faults += static_cast<std::uint64_t>(lf && !left_fault_) +
                                   static_cast<std::uint64_t>(rf && !right_fault_);
    latch(HaltReason::kDriveFault);
  }
  left_fault_ = lf;
  right_fault_ = rf;

  const std::uint64_t boots = left_.counters().unexpected_boots + right_.counters().unexpected_boots;
  if (boots != boots_seen_) {
    boots_seen_ = boots;
    odometry_.rebase();
    latch(HaltReason::kDriveFault);
  }

  const bool stale = (left_.position_sequence() > 0 && now_ns - left_.last_tpdo_ns() > nodata_ns_) ||
                     (right_.position_sequence() > 0 && now_ns - right_.last_tpdo_ns() > nodata_ns_);
  const bool alive = left_.heartbeat().state() == canopen::HeartbeatConsumer::State::kAlive &&
                     right_.heartbeat().state() == canopen::HeartbeatConsumer::State::kAlive;
  if (stale && alive && !nodata_) {
    ++status_.safety.nodata_events;
    latch(HaltReason::kNoData);
  }
  nodata_ = stale;

  if (motion_ != Motion::kNone && now_ns - last_command_ns_ > command_timeout_ns_) {
    ++status_.safety.command_timeouts;
    motion_ = Motion::kNone;
    follower_.cancel();
  }
}

void BaseController::update_odometry() noexcept {
  if (left_.position_sequence() == left_sequence_ || right_.position_sequence() == right_sequence_) return;
  left_sequence_ = left_.position_sequence();
  right_sequence_ = right_.position_sequence();
  odometry_.update(left_.position(), right_.position());
}

void BaseController::command_drives(double dt) noexcept {
  const HaltReason halt = status_.halt_reason;
  const bool quick_stop = halt == HaltReason::kHeartbeatLoss || halt == HaltReason::kDriveFault ||
                          halt == HaltReason::kBusOff;
  if (quick_stop) {
    left_controlword_ = right_controlword_ = cia402::controlword::kQuickStop;
    left_target_ = right_target_ = 0;
    limiter_.reset();
    status_.commanded = {};
    status_.state = BaseState::kHalted;
    return;
  }
  const bool enabled = left_.cia402_state() == cia402::State::kOperationEnabled &&
                       right_.cia402_state() == cia402::State::kOperationEnabled;
  if (want_enabled_) {
    left_controlword_ = cia402::enable_command(left_.cia402_state(), left_.last_controlword());
    right_controlword_ = cia402::enable_command(right_.cia402_state(), right_.last_controlword());
  } else {
    left_controlword_ = right_controlword_ = cia402::controlword::kShutdown;
  }

  Twist2D target{};
  if (halt == HaltReason::kNone) {
    if (motion_ == Motion::kVelocity) {
      target = velocity_target_;
    } else if (motion_ == Motion::kFollower) {
      target = follower_.update(odometry_.pose());
      if (!follower_.active()) motion_ = Motion::kNone;
    }
  }
  if (!enabled) {
    limiter_.reset();
    status_.commanded = {};
    left_target_ = right_target_ = 0;
    status_.state = halt == HaltReason::kNoData ? BaseState::kNoData
                    : want_enabled_            ? BaseState::kEnabling
                                               : BaseState::kReady;
    return;
  }
  const Twist2D out = limiter_.apply(target, dt);
  status_.commanded = out;
  const WheelSpeeds wheels = kinematics_.wheels(out);
  left_target_ = kinematics_.to_drive_velocity(wheels.left, config_.left.inverted);
  right_target_ = kinematics_.to_drive_velocity(wheels.right, config_.right.inverted);
  if (halt == HaltReason::kNoData) {
    status_.state = BaseState::kNoData;
  } else if (motion_ != Motion::kNone) {
    status_.state = BaseState::kMoving;
  } else {
    status_.state = limiter_.stopped() ? BaseState::kReady : BaseState::kStopping;
  }
}

void BaseController::update(std::int64_t now_ns) noexcept {
  if (!configured_ || !started_) return;
  ++status_.ticks;
  const double dt = have_updated_ ? std::clamp(static_cast<double>(now_ns - last_update_ns_) * 1e-9, 0.0, 0.1)
                                  : static_cast<double>(period_ns_) * 1e-9;
  have_updated_ = true;
  last_update_ns_ = now_ns;

  if (status_.state == BaseState::kFault) {
    refresh_status();
    return;
  }
  left_.update(now_ns, pending_);
  right_.update(now_ns, pending_);
  if (left_.phase() == DriveChannel::Phase::kFailed || right_.phase() == DriveChannel::Phase::kFailed) {
    status_.state = BaseState::kFault;
    motion_ = Motion::kNone;
    refresh_status();
    return;
  }

  if (status_.bus == BusHealth::kBusOff) {
    if (status_.state != BaseState::kBusOff) {
      ++status_.safety.bus_offs;
      latch(HaltReason::kBusOff);
      status_.halt_reason = HaltReason::kBusOff;
      left_.disarm_heartbeat();
      right_.disarm_heartbeat();
    }
    status_.state = BaseState::kBusOff;
    pending_.clear();
    left_target_ = right_target_ = 0;
    limiter_.reset();
    refresh_status();
    return;
  }
  if (status_.state == BaseState::kBusOff) status_.state = BaseState::kReconnecting;
  if (status_.state == BaseState::kReconnecting) {
    const bool alive = left_.heartbeat().state() == canopen::HeartbeatConsumer::State::kAlive &&
                       right_.heartbeat().state() == canopen::HeartbeatConsumer::State::kAlive;
    if (!alive) {
      refresh_status();
      return;
    }
    status_.state = BaseState::kHalted;
  }

  if (!left_.operational() || !right_.operational()) {
    check_safety(now_ns);
    status_.state = BaseState::kBringUp;
    left_target_ = right_target_ = 0;
    refresh_status();
    return;
  }
  update_odometry();
  check_safety(now_ns);
  command_drives(dt);
  refresh_status();
}

void BaseController::write(TxQueue& out) noexcept {
  for (const core::CanFrame& f : pending_) {
    if (!out.push_back(f)) ++status_.protocol.tx_dropped;
  }
  pending_.clear();
  const BaseState s = status_.state;
  if (!started_ || s == BaseState::kUnconfigured || s == BaseState::kFault || s == BaseState::kBusOff) return;
  if (s != BaseState::kReconnecting) {
    if (left_.operational() && !out.push_back(left_.rpdo(left_controlword_, left_target_))) {
      ++status_.protocol.tx_dropped;
    }
    if (right_.operational() && !out.push_back(right_.rpdo(right_controlword_, right_target_))) {
      ++status_.protocol.tx_dropped;
    }
  }
  if (!out.push_back(canopen::encode_sync())) ++status_.protocol.tx_dropped;
  if (!out.push_back(canopen::encode_heartbeat(config_.master_node_id, canopen::NmtState::kOperational))) {
    ++status_.protocol.tx_dropped;
  }
}

void BaseController::refresh_status() noexcept {
  status_.pose = odometry_.pose();
  const WheelSpeeds measured{kinematics_.to_wheel(left_.velocity(), config_.left.inverted),
                             kinematics_.to_wheel(right_.velocity(), config_.right.inverted)};
  status_.measured = kinematics_.body(measured);
  status_.left = drive_status(left_, left_controlword_, left_target_);
  status_.right = drive_status(right_, right_controlword_, right_target_);
  ProtocolCounters& p = status_.protocol;
  const DriveCounters& l = left_.counters();
  const DriveCounters& r = right_.counters();
  p.sdo_timeouts = l.sdo_timeouts + r.sdo_timeouts;
  p.sdo_aborts = l.sdo_aborts + r.sdo_aborts;
  p.boot_retries = l.boot_retries + r.boot_retries;
  p.unexpected_boots = l.unexpected_boots + r.unexpected_boots;
  p.bad_frames = l.bad_frames + r.bad_frames;
  p.emergencies = l.emergencies + r.emergencies;
}

}  // namespace nbvscout::base
