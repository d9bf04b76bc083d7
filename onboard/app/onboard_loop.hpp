// OnboardLoop: nbvscout-onboard's one real-time loop. It serves the Sick
// link, the fitter, the Sick sensor server, the base controller and the
// radio link from one thread, by the constexpr schedule of
// onboard/runtime/schedule.hpp, in the ros2_control life cycle:
//
//   configure()  once: allocates everything, sized from config/robot.yaml
//                (the scan queue, the resend ring), reads the link key,
//                configures and validates every state machine; touches no
//                device.
//   activate()   once: the signalfd (SIGINT, SIGTERM), the timerfd, the
//                device locks (the serial device's UUCP lock file and the
//                CAN interface and node set's flock in runtime.lock_dir;
//                one taken is device_locked(), naming the holder's PID), the
//                CAN bus, the first open of the serial port (TIOCEXCL), then
//                the real-time requests (affinity, mlockall, SCHED_FIFO; each
//                refused one is reported and the loop carries on without it).
//                The locks are held until the loop is destroyed, across any
//                reopen of a vanished serial device.
//   read()       waits in poll(2) on the timerfd, the signalfd, the CAN
//                socket and the link socket (the loop's only wait), then
//                takes timer ticks, signals and CAN frames in;
//   update()     runs every task that is due, in table order: base control
//                (50 Hz, the timer), Sick intake (every 5 ms), protective
//                field and fit (one queued scan per wake-up), sensor server (after a fit:
//                LocalModels and RawScans to the link), link I/O (socket
//                ready, or every 10 ms), status (10 Hz);
//   write()      sends the CAN frames of the control cycle.
// The serial port is the one descriptor not in the poll set: Linux's tty
// poll (n_tty_poll) waits for the tty's flip-buffer worker, a SCHED_OTHER
// kernel thread, whenever fewer than VMIN bytes are in, and with the LMS
// streaming under CPU load that stalled this loop, at SCHED_FIFO, for 20 ms
// to 1 s (control start latency: worst 86-970 ms polled, 0.2 ms not; see
// tests/onboard/app/deadline_test.cpp). So the intake reads the port on the
// timer, every 5 ms (FIONREAD, then read(2) of what is there, which never
// waits for that worker); a scan reaches the fit at most one tick after its
// last byte, and its stamp is that read's time.
// Each run is stamped with CLOCK_MONOTONIC at release, start and end, and
// counted as an overrun when it ends after release + budget; the overruns
// go out in the robot's Status.
//
// State changes of the link (authenticated, refused and why, lost), the LMS
// (streaming, lost and why) and the drives (operational, fault, halted) are
// logged once each with their reason (HealthLog) into a fixed ring of lines
// (EventLog), which the status task writes to stderr through a descriptor
// that never blocks (hal/os/nonblocking_output.hpp); a line that does not
// fit waits for the next run.
//
// Commands from the link (already authenticated and clamped by LinkClient)
// go to the base controller (stop, waypoint path, rotate; a 360-degree view
// is View360's four stops) and to SensorModes (speed mode, batch,
// averaging, continuous, raw scan). The base's motion watchdog runs from the
// link's last valid motion command: its receive time is the command's time
// and is given to the controller as keep-alive every cycle, so the base
// stops command_timeout_s after the last valid motion command (robot.yaml
// makes that equal to the link's limits.motion_timeout_s). The planner must
// therefore repeat a motion command (e.g. the rest of its path) within that
// time; during a 360-degree view, which is the robot's own sequence, the
// loop keeps the base alive while the link is connected. Per-waypoint and
// turn-rate values of a command are not used: the base follows at its
// follower's cruise and rotate speeds, which robot.yaml keeps within the
// link's limits.
//
// Protective stop: every scan, before its fit, is checked by
// safety::ProtectiveField (the robot's disc from config/protective_stop.yaml
// swept along the base's commanded arc for its stopping distance at the
// current speed, v^2 / (2 a) with a the limiter's deceleration, plus the
// distance covered in the latency: one scan period, the telegram's wire
// time, one intake tick and one control cycle, plus margin_m). A return
// inside the field engages the stop: the base decelerates to rest (the
// controlled stop of a Stop command), any 360-degree view is cancelled, and
// the Status reports state stopped with fault::kProtectiveStop and the
// counters. While it holds, a motion command is taken only if it is a new
// command (a command id after the one that was running) whose first segment
// is clear in the latest scan: a path's straight drive toward its first
// waypoint (at cruise speed, up to the waypoint plus the margin), or a
// rotation (the disc alone); a refused one is counted. The LMS sees only
// its field of view, so a first segment behind the robot is checked once
// the robot has turned to it, by the per-scan check. Engaging and clearing
// are one stderr line each.
//
// SIGINT/SIGTERM (or request_stop()): the motors stop first. The base is
// told to stop and the loop keeps running every task until the base stands
// still (or runtime.stop_timeout_s passes, or a second signal comes); only
// then does finished() turn true and the program close its devices.
//
// Allocation: none after activate(), and no exceptions or blocking calls in
// read/update/write, with one exemption: when the serial device vanished
// and reappears, reopening it allocates inside LibSerial (its pimpl and the
// path string, hal/serial/serial_port.hpp). tests/onboard/app/allocation_test.cpp
// checks this with counting allocators.
//
// Memory: about 410 KiB in the object (the sensor server 180 KiB, the task
// histograms 200 KiB, the link client 38 KiB, the protective field's beam
// points 6.4 KiB), which the caller puts on the
// heap, plus the resend ring (link.resend_ring_models * 16 B +
// link.resend_ring_bytes) and runtime.scan_queue scans of 1.7 KiB.
// Per wake-up: O(descriptors + bytes read + frames) plus one fit,
// O(n log n) typical in the beams, and one protective field check, O(n).
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <string>

#include "hal/can/can_node_lock.hpp"
#include "hal/can/socket_can_bus.hpp"
#include "hal/can/virtual_can_bus.hpp"
#include "hal/os/nonblocking_output.hpp"
#include "hal/os/poller.hpp"
#include "hal/os/realtime_setup.hpp"
#include "hal/os/signal_fd.hpp"
#include "hal/os/timer_fd.hpp"
#include "hal/serial/serial_port.hpp"
#include "hal/serial/uucp_lock.hpp"
#include "offboard_link/driver/link_client_driver.hpp"
#include "offboard_link/link_client.hpp"
#include "offboard_link/link_key.hpp"
#include "offboard_link/local_model.hpp"
#include "offboard_link/raw_scan.hpp"
#include "offboard_link/resend_ring.hpp"
#include "offboard_link/status.hpp"
#include "onboard/app/event_log.hpp"
#include "onboard/app/health_log.hpp"
#include "onboard/app/robot_config.hpp"
#include "onboard/app/scan_queue_sink.hpp"
#include "onboard/app/sensor_modes.hpp"
#include "onboard/app/view_360.hpp"
#include "onboard/base/base_controller.hpp"
#include "onboard/runtime/bounded_queue.hpp"
#include "onboard/runtime/periodic_release.hpp"
#include "onboard/runtime/pose_history.hpp"
#include "onboard/runtime/schedule.hpp"
#include "onboard/runtime/task_stats.hpp"
#include "onboard/safety/protective_field.hpp"
#include "onboard/sensor_server/sick_sensor_server.hpp"
#include "onboard/sick/lms_driver.hpp"

namespace nbvscout::app {

class OnboardLoop {
 public:
  enum class Phase : std::uint8_t { kUnconfigured, kConfigured, kActive, kStopping, kFinished };

  struct ActivateOptions {
    bool handle_signals = true;  // SIGINT/SIGTERM through a signalfd (call before any thread starts)
  };

  struct Counters {
    std::uint64_t wakeups = 0;
    std::uint64_t timer_ticks = 0;
    std::uint64_t missed_ticks = 0;  // timer expirations the loop did not see one by one
    std::uint64_t poll_errors = 0;
    std::uint64_t signals = 0;
    std::uint64_t can_rx_frames = 0;
    std::uint64_t can_rx_errors = 0;
    std::uint64_t can_rx_budget_exhausted = 0;  // wake-ups that left CAN frames queued
    std::uint64_t can_tx_frames = 0;
    std::uint64_t can_tx_refused = 0;
    std::uint64_t models_submitted = 0;
    std::uint64_t models_dropped = 0;  // the resend ring was full
    std::uint64_t models_rejected = 0;
    std::uint64_t models_truncated = 0;
    std::uint64_t raw_scans_sent = 0;
    std::uint64_t raw_scans_dropped = 0;
    std::uint64_t commands = 0;
    std::uint64_t commands_refused = 0;  // by the base controller, while stopping, or by the protective stop
    std::uint64_t field_checks = 0;         // scans checked by the protective field
    std::uint64_t field_blocked_scans = 0;  // ... with a return inside the field
    std::uint64_t protective_stops = 0;     // times the protective stop engaged
    std::uint64_t protective_refusals = 0;  // motion commands refused while it held: first segment not clear
  };

  explicit OnboardLoop(const RobotConfig& config);
  ~OnboardLoop();
  OnboardLoop(const OnboardLoop&) = delete;
  OnboardLoop& operator=(const OnboardLoop&) = delete;

  [[nodiscard]] bool configure(std::string& error);
  [[nodiscard]] bool activate(const ActivateOptions& options, hal::os::RealtimeOutcome& realtime,
                              std::string& error);

  void read() noexcept;
  void update() noexcept;
  void write() noexcept;

  // Starts the clean shutdown, as SIGINT/SIGTERM does.
  void request_stop() noexcept;
  [[nodiscard]] Phase phase() const noexcept { return phase_; }
  [[nodiscard]] bool finished() const noexcept { return phase_ == Phase::kFinished; }
  // The base stood still when the loop finished (false: stop_timeout_s ran out, or a second signal).
  [[nodiscard]] bool stopped_cleanly() const noexcept { return stopped_cleanly_; }
  // activate() failed because another process holds a device's lock.
  [[nodiscard]] bool device_locked() const noexcept { return device_locked_; }
  [[nodiscard]] int last_signal() const noexcept { return last_signal_; }

  // Starts a new measurement window for the task statistics.
  void reset_stats() noexcept;
  [[nodiscard]] const runtime::TaskStats& stats(runtime::Task t) const noexcept { return stats_[runtime::index(t)]; }
  [[nodiscard]] const Counters& counters() const noexcept { return counters_; }
  [[nodiscard]] const base::BaseController& base() const noexcept { return *controller_; }
  [[nodiscard]] const sick::LmsDriver& sick_driver() const noexcept { return *driver_; }
  [[nodiscard]] const sensor_server::SickSensorServer& sensor_server() const noexcept { return *server_; }
  [[nodiscard]] const link::LinkClient& link_client() const noexcept { return *link_; }
  [[nodiscard]] const View360& view() const noexcept { return view_; }
  // State changes with their reasons (HealthLog), not yet written out.
  [[nodiscard]] EventLog& log() noexcept { return log_; }
  [[nodiscard]] const link::Status& status() const noexcept { return status_; }
  [[nodiscard]] std::uint64_t scans_dropped() const noexcept { return queue_.drops(); }
  [[nodiscard]] bool at_rest() const noexcept;
  // The protective stop holds the base (until a new command with a clear first segment).
  [[nodiscard]] bool protective_stop() const noexcept { return protective_stop_; }
  [[nodiscard]] const safety::FieldCheck& last_field_block() const noexcept { return field_block_; }

 private:
  struct Run {
    std::int64_t release = 0;
    std::int64_t start = 0;
  };

  [[nodiscard]] Run begin(runtime::Task t, bool event, std::int64_t event_release) noexcept;
  void end(runtime::Task t, const Run& run) noexcept;
  void drain_can() noexcept;
  void on_signal(int signal_number) noexcept;
  void run_base_control() noexcept;
  void run_intake() noexcept;
  void run_protective_field() noexcept;
  void run_fit() noexcept;
  void run_sensor_server() noexcept;
  void run_link() noexcept;
  void run_status() noexcept;
  void route(const link::LinkClient::ReceivedCommand& rc) noexcept;
  [[nodiscard]] double field_latency_s() const noexcept;
  // While the protective stop holds: true (and the stop cleared) if `c` may run.
  [[nodiscard]] bool release_protective_stop(const link::Command& c) noexcept;
  void submit(const sensor_server::ServedScan& scan, std::uint8_t view_stop) noexcept;
  void build_status(std::int64_t now) noexcept;
  void drain_log() noexcept;

  RobotConfig config_;
  Phase phase_ = Phase::kUnconfigured;

  // Devices (hal/). The locks are declared first, so they go last.
  hal::serial::UucpLock serial_lock_;
  hal::can::CanNodeLock can_lock_;
  bool device_locked_ = false;
  std::unique_ptr<hal::serial::SerialPort> port_;
  std::unique_ptr<hal::can::SocketCanBus> socket_can_;
  std::unique_ptr<hal::can::VirtualCanBus> virtual_can_;
  hal::can::CanBus* bus_ = nullptr;
  hal::os::TimerFd timer_;
  hal::os::SignalFd signals_;
  hal::os::Poller poller_;
  std::size_t slot_timer_ = 0;
  std::size_t slot_signals_ = 0;
  std::size_t slot_can_ = 0;
  std::size_t slot_link_ = 0;

  // State machines (onboard/, offboard_link/).
  std::unique_ptr<base::BaseController> controller_;
  std::unique_ptr<sensor_server::SickSensorServer> server_;
  std::unique_ptr<sick::LmsScan[]> queue_storage_;
  runtime::BoundedQueue<sick::LmsScan> queue_;
  std::unique_ptr<ScanQueueSink> sink_;
  std::unique_ptr<sick::LmsDriver> driver_;
  std::unique_ptr<SensorModes> modes_;
  View360 view_;
  link::LinkKey key_;
  std::unique_ptr<link::RingRecord[]> ring_records_;
  std::unique_ptr<std::uint8_t[]> ring_bytes_;
  std::unique_ptr<link::ResendRing> ring_;
  std::unique_ptr<link::LinkClient> link_;
  std::unique_ptr<link::LinkClientDriver> link_driver_;
  std::unique_ptr<link::LocalModel> model_;
  std::unique_ptr<link::RawScan> raw_;

  // Schedule and measurements.
  std::array<runtime::PeriodicRelease, runtime::kTaskCount> releases_{};
  std::array<runtime::TaskStats, runtime::kTaskCount> stats_{};
  runtime::PoseHistory poses_;
  base::TxQueue tx_;
  Run control_run_{};
  bool control_pending_ = false;
  bool fit_ran_ = false;
  bool link_ready_ = false;
  std::int64_t now_ns_ = 0;
  std::int64_t fit_end_ns_ = 0;

  // State changes on stderr, each once (the status task writes them).
  EventLog log_;
  HealthLog health_;
  hal::os::NonBlockingOutput log_out_;

  // The protective stop (the latest scan's beams in the robot frame).
  safety::ProtectiveField field_;
  std::array<core::Vec2, core::kMaxBeams> field_points_{};
  std::size_t field_count_ = 0;
  safety::FieldCheck field_block_{};  // what engaged the stop last
  bool protective_stop_ = false;
  std::uint32_t last_motion_command_id_ = 0;
  std::uint32_t stop_command_id_ = 0;  // the motion command that was running when the stop engaged

  // Robot state for the Status.
  link::Status status_{};
  std::uint64_t served_seen_ = 0;
  std::uint64_t watchdog_trips_seen_ = 0;
  bool watchdog_tripped_ = false;
  bool stopped_by_command_ = false;
  bool raw_requested_ = false;
  std::int64_t stop_begin_ns_ = 0;
  bool stopped_cleanly_ = false;
  int last_signal_ = 0;
  Counters counters_{};
};

}  // namespace nbvscout::app
