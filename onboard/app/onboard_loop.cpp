#include "onboard/app/onboard_loop.hpp"

#include <sodium.h>

#include <chrono>
#include <cmath>
#include <csignal>
#include <cstring>

#include <unistd.h>

#include "hal/net/socket_address.hpp"
#include "hal/os/monotonic_clock.hpp"
#include "offboard_link/driver/key_file.hpp"
#include "onboard/app/command_path.hpp"
#include "onboard/app/scan_to_link.hpp"
#include "onboard/sick/wire_timing.hpp"

namespace nbvscout::app {

namespace {

using runtime::Task;
using runtime::spec;

constexpr std::size_t kMaxCanFramesPerWake = 64;
constexpr double kScanTimeoutS = 3.0;  // a 360-degree view's stop waits this long for its scan
// An LMS 2xx measured-values telegram: 2 bytes a beam plus STX, address,
// length (2), command, count (2), status and CRC (2).
constexpr std::size_t kTelegramOverheadBytes = 10;

std::int64_t us_to_ns(std::uint32_t us) { return static_cast<std::int64_t>(us) * 1000; }

link::TimePoint to_time_point(std::int64_t ns) noexcept {
  return link::TimePoint(std::chrono::duration_cast<link::Duration>(std::chrono::nanoseconds(ns)));
}

std::int64_t to_ns(link::TimePoint t) noexcept {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(t.time_since_epoch()).count();
}

base::BusHealth health(hal::can::BusState s) noexcept {
  switch (s) {
    case hal::can::BusState::kBusOff:
      return base::BusHealth::kBusOff;
    case hal::can::BusState::kErrorPassive:
      return base::BusHealth::kErrorPassive;
    case hal::can::BusState::kErrorActive:
    case hal::can::BusState::kErrorWarning:
      break;
  }
  return base::BusHealth::kOk;
}

}  // namespace

OnboardLoop::OnboardLoop(const RobotConfig& config) : config_(config) {}

OnboardLoop::~OnboardLoop() = default;

bool OnboardLoop::configure(std::string& error) {
  if (phase_ != Phase::kUnconfigured) {
    error = "configure() runs once";
    return false;
  }
  const std::string where = config_.path.string() + ": ";
  const std::optional<hal::net::SocketAddress> server =
      hal::net::SocketAddress::parse(config_.link.server_host, config_.link.server_port);
  if (!server) {
    error = where + "link.link.server_host: not a numeric address: " + config_.link.server_host;
    return false;
  }
  std::string message;
  if (link::load_key_file(config_.link.key_file, key_, message) != link::KeyFileError::kOk) {
    error = where + "link.link.key_file: " + message;
    return false;
  }
  if (sodium_init() < 0) {
    error = "libsodium failed to initialise";
    return false;
  }

  safety::ProtectiveFieldParams fp;
  fp.robot_radius_m = config_.protective_stop.robot_radius_m;
  fp.stop_decel_mps2 = config_.base.base.max_linear_accel_mps2;  // the limiter's ramp brakes the controlled stop
  fp.margin_m = config_.protective_stop.margin_m;
  if (field_.configure(fp) != safety::ProtectiveField::ConfigResult::kOk) {
    error = where + "protective_stop: the robot's radius, base limits.max_linear_accel_mps2 and margin_m must be "
                    "> 0, > 0 and >= 0";
    return false;
  }

  controller_ = std::make_unique<base::BaseController>();
  if (const base::ConfigError e = controller_->configure(config_.base.base); e != base::ConfigError::kOk) {
    error = where + "base: " + std::string(base::describe(e));
    return false;
  }
  if (config_.base.can.backend == "socketcan") {
    socket_can_ = std::make_unique<hal::can::SocketCanBus>();
    bus_ = socket_can_.get();
  } else {
    virtual_can_ = std::make_unique<hal::can::VirtualCanBus>();
    bus_ = virtual_can_.get();
  }

  server_ = std::make_unique<sensor_server::SickSensorServer>(config_.sick.server);
  if (server_->configure_status() != sensor_server::ServerStatus::kOk) {
    error = where + "sick: " + sensor_server::describe(server_->configure_status());
    return false;
  }
  modes_ = std::make_unique<SensorModes>(*server_);
  if (const auto s = modes_->start(config_.sick.start); s != sensor_server::ServerStatus::kOk) {
    error = where + "sick: server.mode: " + sensor_server::describe(s);
    return false;
  }
  queue_storage_ = std::make_unique<sick::LmsScan[]>(config_.runtime.scan_queue);
  queue_ = runtime::BoundedQueue<sick::LmsScan>(std::span<sick::LmsScan>(queue_storage_.get(), config_.runtime.scan_queue));
  sink_ = std::make_unique<ScanQueueSink>(queue_);
  port_ = std::make_unique<hal::serial::SerialPort>();
  sick::DriverConfig driver = config_.sick.driver;
  driver.wake_threshold = false;  // the port is read on the timer, never poll()ed
  driver_ = std::make_unique<sick::LmsDriver>(*port_, driver, *sink_);
  view_.configure(config_.runtime.view_settle_s, kScanTimeoutS);

  ring_records_ = std::make_unique<link::RingRecord[]>(config_.link.ring_models);
  ring_bytes_ = std::make_unique<std::uint8_t[]>(config_.link.ring_bytes);
  std::memset(ring_bytes_.get(), 0, config_.link.ring_bytes);  // touch every page before mlockall
  ring_ = std::make_unique<link::ResendRing>(std::span<link::RingRecord>(ring_records_.get(), config_.link.ring_models),
                                             std::span<std::uint8_t>(ring_bytes_.get(), config_.link.ring_bytes));
  std::uint64_t boot_id = 0;
  randombytes_buf(&boot_id, sizeof(boot_id));
  link_ = std::make_unique<link::LinkClient>(key_, *ring_, boot_id);
  if (const link::ClientConfigError e = link_->configure(config_.link.client); e != link::ClientConfigError::kOk) {
    error = where + "link: " + std::string(link::describe(e));
    return false;
  }
  link_driver_ = std::make_unique<link::LinkClientDriver>(*server, *link_);
  HealthLog::Settings hs;
  hs.connect_timeout_s = link::to_seconds(config_.link.client.connect_timeout);
  hs.handshake_timeout_s = link::to_seconds(config_.link.client.handshake_timeout);
  hs.rx_timeout_s = link::to_seconds(config_.link.client.rx_timeout);
  hs.reopen_interval_s = config_.sick.driver.session.reopen_interval_s;
  hs.nodata_periods = config_.sick.driver.session.nodata_periods;
  hs.fault_retry_s = config_.sick.driver.session.fault_retry_s;
  const std::string base_address = config_.link.server_host + ":" + std::to_string(config_.link.server_port);
  health_.configure(base_address, config_.sick.driver.device, hs);
  model_ = std::make_unique<link::LocalModel>();
  raw_ = std::make_unique<link::RawScan>();
  phase_ = Phase::kConfigured;
  return true;
}

bool OnboardLoop::activate(const ActivateOptions& options, hal::os::RealtimeOutcome& realtime, std::string& error) {
  if (phase_ != Phase::kConfigured) {
    error = "activate() needs a configured loop";
    return false;
  }
  if (options.handle_signals && signals_.open({SIGINT, SIGTERM}) != hal::os::SignalFd::Status::kOk) {
    error = std::string("signalfd: ") + std::strerror(signals_.last_error());
    return false;
  }
  if (timer_.open() != hal::os::TimerFd::Status::kOk) {
    error = std::string("timerfd: ") + std::strerror(timer_.last_error());
    return false;
  }
  // One program per robot: the serial device's lock file and the CAN node
  // set's lock, before any device is opened or the link dialled.
  const std::filesystem::path& lock_dir = config_.runtime.lock_dir;
  const std::string& device = config_.sick.driver.device;
  const std::string& interface = config_.base.can.interface;
  switch (serial_lock_.acquire(lock_dir, device)) {
    case hal::serial::UucpLock::Status::kOk:
      break;
    case hal::serial::UucpLock::Status::kHeld:
      device_locked_ = true;
      error = "serial device " + device + " is in use by PID " + std::to_string(serial_lock_.holder_pid()) +
              " (lock file " + serial_lock_.path().string() + "): is another nbvscout-onboard running?";
      return false;
    case hal::serial::UucpLock::Status::kUnreadable:
      device_locked_ = true;
      error = "serial device " + device + ": the lock file " + serial_lock_.path().string() +
              " holds no PID; remove it if no program uses the device";
      return false;
    case hal::serial::UucpLock::Status::kError:
      error = "serial device " + device + ": cannot write its lock file " + serial_lock_.path().string() + ": " +
              std::strerror(serial_lock_.last_error()) + " (runtime.lock_dir)";
      return false;
  }
  const std::array<std::uint8_t, 2> nodes{config_.base.base.left.node_id, config_.base.base.right.node_id};
  switch (can_lock_.acquire(lock_dir, interface, nodes)) {
    case hal::can::CanNodeLock::Status::kOk:
      break;
    case hal::can::CanNodeLock::Status::kHeld:
      device_locked_ = true;
      error = "CAN interface " + interface + " nodes " + std::to_string(nodes[0]) + " and " +
              std::to_string(nodes[1]) + " are driven by " +
              (can_lock_.holder_pid() > 0 ? "PID " + std::to_string(can_lock_.holder_pid()) : "another process") +
              " (lock file " + can_lock_.path().string() + "): is another nbvscout-onboard running?";
      return false;
    case hal::can::CanNodeLock::Status::kError:
      error = "CAN interface " + interface + ": cannot take its lock file " + can_lock_.path().string() + ": " +
              std::strerror(can_lock_.last_error()) + " (runtime.lock_dir)";
      return false;
  }
  if (socket_can_) {
    if (const auto s = socket_can_->open(interface, {}); s != hal::can::SocketCanBus::OpenStatus::kOk) {
      error = "CAN interface " + interface + ": " + hal::can::describe(s);
      return false;
    }
  } else if (const auto s = virtual_can_->open(interface, {}); s != hal::can::VirtualCanBus::OpenStatus::kOk) {
    error = "virtual CAN bus " + interface + ": " + hal::can::describe(s);
    return false;
  }

  // Log lines from here on go out through a descriptor that never blocks.
  (void)log_out_.open(STDERR_FILENO);

  // The LMS session's first action opens the serial port (LibSerial
  // allocates then), so it runs here, in the initialisation.
  driver_->start();
  (void)driver_->update();
  health_.on_sensor(*driver_, log_);

  hal::os::RealtimeRequest rt;
  rt.sched_fifo = config_.runtime.sched_fifo;
  rt.priority = config_.runtime.sched_priority;
  rt.lock_memory = config_.runtime.mlockall;
  rt.cpu = config_.runtime.cpu;
  realtime = hal::os::apply_realtime(rt);

  const std::int64_t now = hal::os::now_ns();
  const std::int64_t tick = static_cast<std::int64_t>(std::llround(config_.runtime.tick_period_s * 1e9));
  const std::int64_t first = now + tick;
  if (timer_.start(first, tick) != hal::os::TimerFd::Status::kOk) {
    error = std::string("timerfd: ") + std::strerror(timer_.last_error());
    return false;
  }
  for (const runtime::TaskSpec& s : runtime::kSchedule) {
    if (runtime::periodic(s)) releases_[runtime::index(s.task)].configure(first, us_to_ns(s.period_us));
  }
  controller_->start(now);
  now_ns_ = now;
  phase_ = Phase::kActive;
  return true;
}

void OnboardLoop::reset_stats() noexcept {
  for (runtime::TaskStats& s : stats_) {
    s.runs = s.overruns = s.skipped_releases = 0;
    s.worst_run_ns = s.worst_latency_ns = 0;
    s.latency.clear();
    s.run_time.clear();
  }
}

void OnboardLoop::request_stop() noexcept {
  if (phase_ == Phase::kActive) {
    phase_ = Phase::kStopping;
    stop_begin_ns_ = hal::os::now_ns();
    view_.cancel();
    controller_->command_stop();
  }
}

void OnboardLoop::on_signal(int signal_number) noexcept {
  ++counters_.signals;
  last_signal_ = signal_number;
  if (phase_ == Phase::kStopping) {
    stopped_cleanly_ = at_rest();
    phase_ = Phase::kFinished;  // a second signal: do not wait any longer
    return;
  }
  request_stop();
}

bool OnboardLoop::at_rest() const noexcept {
  const base::BaseStatus& s = controller_->status();
  const bool moving_state =
      s.state == base::BaseState::kMoving || s.state == base::BaseState::kStopping || s.state == base::BaseState::kEnabling;
  return !moving_state && !controller_->follower().active() && std::abs(s.measured.v) < 0.01 &&
         std::abs(s.measured.w) < 0.02 && s.commanded.v == 0.0 && s.commanded.w == 0.0;
}

// --- read ------------------------------------------------------------------

void OnboardLoop::read() noexcept {
  poller_.clear();
  (void)poller_.add(timer_.fd(), POLLIN, slot_timer_);
  (void)poller_.add(signals_.fd(), POLLIN, slot_signals_);
  (void)poller_.add(bus_->poll_fd(), POLLIN, slot_can_);
  const pollfd lp = link_driver_->poll_request();
  (void)poller_.add(lp.fd, lp.events, slot_link_);
  // A scan still queued for the fit: look at the descriptors, do not sleep.
  const hal::os::Poller::Status st = poller_.wait(queue_.empty() ? -1 : 0);
  if (st == hal::os::Poller::Status::kSystemError) ++counters_.poll_errors;
  now_ns_ = hal::os::now_ns();
  ++counters_.wakeups;
  if (poller_.readable(slot_timer_)) {
    std::uint64_t n = 0;
    if (timer_.read_expirations(n) == hal::os::TimerFd::Status::kOk && n > 0) {
      counters_.timer_ticks += n;
      counters_.missed_ticks += n - 1;
    }
  }
  if (poller_.readable(slot_signals_)) {
    for (int i = 0; i < 4; ++i) {
      int sig = 0;
      if (signals_.read(sig) != hal::os::SignalFd::Status::kOk || sig == 0) break;
      on_signal(sig);
    }
  }
  link_ready_ = poller_.revents(slot_link_) != 0;
  if (poller_.readable(slot_can_)) drain_can();
}

void OnboardLoop::drain_can() noexcept {
  core::TimedCanFrame frame;
  std::size_t n = 0;
  for (; n < kMaxCanFramesPerWake; ++n) {
    const hal::can::ReceiveStatus s = bus_->receive(frame);
    if (s == hal::can::ReceiveStatus::kEmpty) break;
    if (s == hal::can::ReceiveStatus::kFrame) {
      ++counters_.can_rx_frames;
      controller_->read(frame.frame, now_ns_);
    } else if (s == hal::can::ReceiveStatus::kError) {
      ++counters_.can_rx_errors;
    }
  }
  if (n == kMaxCanFramesPerWake) ++counters_.can_rx_budget_exhausted;
}

// --- update ----------------------------------------------------------------

OnboardLoop::Run OnboardLoop::begin(Task t, bool event, std::int64_t event_release) noexcept {
  Run r;
  runtime::PeriodicRelease& rel = releases_[runtime::index(t)];
  if (runtime::periodic(spec(t)) && rel.due(now_ns_)) {
    std::uint64_t skipped = 0;
    r.release = rel.take(now_ns_, skipped);
    stats_[runtime::index(t)].skipped_releases += skipped;
    if (event && event_release < r.release) r.release = event_release;
  } else {
    r.release = event_release;
  }
  r.start = hal::os::now_ns();
  return r;
}

void OnboardLoop::end(Task t, const Run& run) noexcept {
  stats_[runtime::index(t)].record(run.release, run.start, hal::os::now_ns(), us_to_ns(spec(t).budget_us));
}

void OnboardLoop::update() noexcept {
  if (phase_ != Phase::kActive && phase_ != Phase::kStopping) return;
  fit_ran_ = false;
  if (releases_[runtime::index(Task::kBaseControl)].due(now_ns_)) run_base_control();
  if (releases_[runtime::index(Task::kSickIntake)].due(now_ns_)) run_intake();
  if (!queue_.empty()) {
    run_protective_field();
    run_fit();
  }
  if (fit_ran_) run_sensor_server();
  if (link_ready_ || releases_[runtime::index(Task::kLinkIo)].due(now_ns_)) run_link();
  if (releases_[runtime::index(Task::kStatus)].due(now_ns_)) run_status();
}

void OnboardLoop::run_base_control() noexcept {
  control_run_ = begin(Task::kBaseControl, false, now_ns_);
  const std::int64_t now = control_run_.start;
  controller_->set_bus_health(health(bus_->state()));
  if (const std::optional<link::TimePoint> t = link_->last_motion_command()) controller_->keep_alive(to_ns(*t));
  if (view_.active() && link_->state() == link::LinkClient::State::kConnected) controller_->keep_alive(now);
  controller_->update(now);
  const base::BaseStatus& s = controller_->status();
  health_.on_drives(s, log_);
  poses_.add(now, s.pose);
  if (s.safety.command_timeouts != watchdog_trips_seen_) {
    watchdog_trips_seen_ = s.safety.command_timeouts;
    watchdog_tripped_ = true;
  }
  const bool rest = at_rest();
  if (phase_ == Phase::kActive) {
    const View360::Request r = view_.on_cycle(now, rest);
    if (r.take_scan) modes_->request_single_scan();
    if (r.rotate && controller_->command_rotate(View360::kStepRad, now) !=
                        base::BaseController::CommandResult::kAccepted) {
      ++counters_.commands_refused;
      view_.rotation_refused();
    }
  } else if (phase_ == Phase::kStopping) {
    controller_->command_stop();
    if (rest) {
      stopped_cleanly_ = true;
      phase_ = Phase::kFinished;
    } else if (now - stop_begin_ns_ > static_cast<std::int64_t>(config_.runtime.stop_timeout_s * 1e9)) {
      stopped_cleanly_ = false;
      phase_ = Phase::kFinished;
    }
  }
  tx_.clear();
  controller_->write(tx_);
  control_pending_ = true;
}

void OnboardLoop::run_intake() noexcept {
  const Run r = begin(Task::kSickIntake, false, now_ns_);
  (void)driver_->update();
  health_.on_sensor(*driver_, log_);
  driver_->request_output(server_->wanted_output());
  end(Task::kSickIntake, r);
}

double OnboardLoop::field_latency_s() const noexcept {
  // From a beam's measurement to the control cycle that starts braking: the
  // scan's own period (its first beam is that old), its telegram on the
  // wire, the intake tick that reads it and one control cycle.
  const sick::LmsSession& session = driver_->session();
  const double wire = sick::wire_seconds(2 * session.beams() + kTelegramOverheadBytes, session.baud());
  return session.scan_period_s() + wire + config_.runtime.tick_period_s + static_cast<double>(controller_->period_ns()) * 1e-9;
}

void OnboardLoop::run_protective_field() noexcept {
  const sick::LmsScan& scan = queue_.front();
  const Run r = begin(Task::kProtectiveField, true, scan.stamp_ns);
  field_count_ = safety::to_robot_frame(scan.scan, config_.protective_stop.sensor_mount, field_points_);
  const base::BaseStatus& b = controller_->status();
  const safety::FieldCheck c = field_.check(std::span<const core::Vec2>(field_points_.data(), field_count_), b.commanded,
                                            b.measured, field_latency_s());
  ++counters_.field_checks;
  if (c.blocked) {
    ++counters_.field_blocked_scans;
    if (!protective_stop_) {
      protective_stop_ = true;
      field_block_ = c;
      stop_command_id_ = last_motion_command_id_;
      ++counters_.protective_stops;
      view_.cancel();
      controller_->command_stop();
      log_.add("nbvscout-onboard: protective stop: engaged (%llu): a return at x %.3f m, y %.3f m (robot frame, %.3f m from the centre) "
               "inside the %.3f m field at %.2f m/s commanded %.2f m/s %.2f rad/s; decelerating to rest, command %u "
               "held",
               static_cast<unsigned long long>(counters_.protective_stops), c.nearest.x, c.nearest.y,
               c.nearest_range_m, c.length_m, b.measured.v, b.commanded.v, b.commanded.w,
               static_cast<unsigned>(stop_command_id_));
    }
  }
  end(Task::kProtectiveField, r);
}

bool OnboardLoop::release_protective_stop(const link::Command& c) noexcept {
  if (c.command_id == stop_command_id_) return false;  // not a new command
  const std::span<const core::Vec2> points(field_points_.data(), field_count_);
  CommandPath storage{};
  const std::span<const base::Waypoint> path = command_path(c, storage);
  const char* what = path.empty() ? "a rotation in place" : "its first segment";
  const safety::FieldCheck check = field_.check_release(
      points, path, controller_->status().pose,
      config_.base.base.follower.position_tolerance_m, config_.base.base.follower.cruise_speed_mps, field_latency_s());
  if (check.blocked) return false;
  protective_stop_ = false;
  log_.add("nbvscout-onboard: protective stop: cleared by command %u: %s is clear (%llu returns checked)",
           static_cast<unsigned>(c.command_id), what, static_cast<unsigned long long>(field_count_));
  return true;
}

void OnboardLoop::run_fit() noexcept {
  const sick::LmsScan& scan = queue_.front();
  const Run r = begin(Task::kFit, true, scan.stamp_ns);
  server_->on_scan(scan);
  queue_.pop();
  end(Task::kFit, r);
  fit_ran_ = true;
  fit_end_ns_ = hal::os::now_ns();
}

void OnboardLoop::submit(const sensor_server::ServedScan& scan, std::uint8_t view_stop) noexcept {
  const core::Pose2 pose = poses_.at(scan.raw.stamp_ns);
  if (!to_local_model(scan, pose, config_.sensing, view_stop, *model_)) ++counters_.models_truncated;
  switch (link_->submit_local_model(*model_)) {
    case link::LinkClient::Submit::kQueued:
      ++counters_.models_submitted;
      break;
    case link::LinkClient::Submit::kDroppedRingFull:
      ++counters_.models_dropped;
      break;
    case link::LinkClient::Submit::kRejected:
      ++counters_.models_rejected;
      break;
  }
  if (raw_requested_) {
    raw_requested_ = false;
    to_raw_scan(scan, pose, *raw_);
    if (link_->submit_raw_scan(*raw_)) {
      ++counters_.raw_scans_sent;
    } else {
      ++counters_.raw_scans_dropped;
    }
  }
}

void OnboardLoop::run_sensor_server() noexcept {
  const Run r = begin(Task::kSensorServer, true, fit_end_ns_);
  if (modes_->collecting() && server_->batch_ready()) {
    const std::span<const sensor_server::ServedScan> batch = server_->batch();
    const std::uint8_t view_stop = modes_->single_pending() ? view_.scanning_stop() : std::uint8_t{0};
    for (const sensor_server::ServedScan& s : batch) submit(s, view_stop);
    if (modes_->single_pending()) view_.scan_sent();
    modes_->batch_sent(batch.size());
  } else if (const sensor_server::ServedScan* s = server_->latest_after(served_seen_)) {
    served_seen_ = s->sequence;
    if (modes_->streaming()) submit(*s, 0);
  }
  end(Task::kSensorServer, r);
}

void OnboardLoop::route(const link::LinkClient::ReceivedCommand& rc) noexcept {
  ++counters_.commands;
  const link::Command& c = rc.command;
  const std::int64_t t = to_ns(rc.received);
  if (link::is_motion(c.kind) && phase_ != Phase::kActive) {
    ++counters_.commands_refused;  // shutting down: only the stop runs
    return;
  }
  const bool moves = link::is_motion(c.kind) && c.kind != link::CommandKind::kStop;
  if (moves && protective_stop_ && !release_protective_stop(c)) {
    ++counters_.commands_refused;
    ++counters_.protective_refusals;
    return;
  }
  base::BaseController::CommandResult result = base::BaseController::CommandResult::kAccepted;
  switch (c.kind) {
    case link::CommandKind::kStop:
      view_.cancel();
      controller_->command_stop();
      stopped_by_command_ = true;
      break;
    case link::CommandKind::kWaypointPath: {
      view_.cancel();
      CommandPath storage{};
      result = controller_->command_path(command_path(c, storage), std::nullopt, t);
      break;
    }
    case link::CommandKind::kRotate:
      view_.cancel();
      result = controller_->command_rotate(c.angle_rad, t);
      break;
    case link::CommandKind::kView360:
      view_.start(t);
      break;
    case link::CommandKind::kSetSpeedMode:
      modes_->set_rate(c.scans_per_s);
      break;
    case link::CommandKind::kSetBatch:
      modes_->request_batch(c.batch);
      break;
    case link::CommandKind::kSetAveraging:
      modes_->set_averaging(c.averaging);
      break;
    case link::CommandKind::kSetContinuous:
      modes_->set_continuous(c.continuous);
      break;
    case link::CommandKind::kRequestRawScan:
      raw_requested_ = true;
      break;
  }
  if (result != base::BaseController::CommandResult::kAccepted) {
    ++counters_.commands_refused;
  } else if (moves) {
    stopped_by_command_ = false;
    watchdog_tripped_ = false;
    last_motion_command_id_ = c.command_id;
  }
}

void OnboardLoop::run_link() noexcept {
  const Run r = begin(Task::kLinkIo, link_ready_, now_ns_);
  link_driver_->service(to_time_point(r.start));
  health_.on_link(*link_, *link_driver_, log_);
  link::LinkClient::ReceivedCommand rc;
  while (link_->pop_command(rc)) route(rc);
  end(Task::kLinkIo, r);
}

void OnboardLoop::build_status(std::int64_t now) noexcept {
  const base::BaseStatus& b = controller_->status();
  link::Status& s = status_;
  s.stamp_s = static_cast<double>(now) * 1e-9;
  s.odometry = core::Pose2{b.pose.x, b.pose.y, b.pose.theta};
  s.speed_m_s = b.measured.v;
  s.turn_rate_rad_s = b.measured.w;
  const base::PathFollower::Phase fp = controller_->follower().phase();
  const bool rotating = fp == base::PathFollower::Phase::kRotating || fp == base::PathFollower::Phase::kFinalRotation;
  if (b.state == base::BaseState::kFault) {
    s.state = link::RobotState::kFault;
  } else if (view_.active()) {
    s.state = link::RobotState::kSensing;
  } else if (b.state == base::BaseState::kMoving || b.state == base::BaseState::kStopping) {
    s.state = rotating ? link::RobotState::kRotating : link::RobotState::kMoving;
  } else if (stopped_by_command_ || watchdog_tripped_ || protective_stop_ || b.state == base::BaseState::kHalted ||
             phase_ != Phase::kActive) {
    s.state = link::RobotState::kStopped;
  } else {
    s.state = link::RobotState::kIdle;
  }
  std::uint32_t faults = 0;
  const sick::LinkState ls = driver_->session().state();
  if (ls == sick::LinkState::kNoData) faults |= link::fault::kLaserNoData;
  if (ls == sick::LinkState::kReconnecting || ls == sick::LinkState::kFault) faults |= link::fault::kLaserReconnecting;
  if (!driver_->session().health().healthy()) faults |= link::fault::kLaserUnhealthy;
  if (b.state == base::BaseState::kHalted || b.state == base::BaseState::kFault || b.state == base::BaseState::kBusOff ||
      b.state == base::BaseState::kReconnecting || b.state == base::BaseState::kNoData) {
    faults |= link::fault::kBaseFault;
  }
  if (watchdog_tripped_) faults |= link::fault::kMotionWatchdog;
  if (protective_stop_) faults |= link::fault::kProtectiveStop;
  s.faults = faults;
  using C = link::StatusCounter;
  s.set(C::kOverrunBaseControl, stats(Task::kBaseControl).overruns);
  s.set(C::kOverrunSickIntake, stats(Task::kSickIntake).overruns);
  s.set(C::kOverrunFit, stats(Task::kFit).overruns);
  s.set(C::kOverrunSensorServer, stats(Task::kSensorServer).overruns);
  s.set(C::kOverrunLinkIo, stats(Task::kLinkIo).overruns);
  s.set(C::kOverrunStatus, stats(Task::kStatus).overruns);
  s.set(C::kScansReceived, queue_.pushes() + queue_.drops());
  s.set(C::kScansDroppedQueueFull, queue_.drops());
  s.set(C::kModelsTruncated, counters_.models_truncated);
  s.set(C::kLaserReconnects, driver_->session().counters().reconnects);
  s.set(C::kBaseCommandTimeouts, b.safety.command_timeouts);
  s.set(C::kBaseCommandsRefused, counters_.commands_refused);
  s.set(C::kTimerTicksMissed, counters_.missed_ticks);
  s.set(C::kOverrunProtectiveField, stats(Task::kProtectiveField).overruns);
  s.set(C::kProtectiveStops, counters_.protective_stops);
  s.set(C::kProtectiveRefusals, counters_.protective_refusals);
}

void OnboardLoop::run_status() noexcept {
  const Run r = begin(Task::kStatus, false, now_ns_);
  build_status(r.start);
  link_->set_status(status_);
  drain_log();
  end(Task::kStatus, r);
}

void OnboardLoop::drain_log() noexcept {
  // Bounded: each pass writes a line or a part of one, or stops.
  for (std::size_t i = 0; i < 2 * EventLog::kLines && !log_.empty(); ++i) {
    const std::size_t n = log_out_.write(log_.front());
    if (n == 0) return;  // the output would block: the rest waits for the next status run
    log_.consume(n);
  }
}

// --- write -----------------------------------------------------------------

void OnboardLoop::write() noexcept {
  if (!control_pending_) return;
  control_pending_ = false;
  for (const core::CanFrame& f : tx_) {
    if (bus_->send(f) == hal::can::SendStatus::kOk) {
      ++counters_.can_tx_frames;
    } else {
      ++counters_.can_tx_refused;
      controller_->note_tx_dropped();
    }
  }
  end(Task::kBaseControl, control_run_);
}

}  // namespace nbvscout::app
