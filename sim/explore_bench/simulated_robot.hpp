// SimulatedRobot: the robot of the exploration benchmark, stepped in
// simulated time as fast as the CPU allows (no real-time pacing, no
// sockets). It stands for nbvscout-sim + nbvscout-onboard of a HIL run: it
// takes the link::Commands the NBV process's ExplorationSession sends and
// gives back what the link would carry, link::LocalModels and link::Statuses.
//
// Each control cycle (control_period_s, the onboard loop's 50 Hz) runs the
// robot's own onboard logic on the simulated clock, as onboard/app's
// OnboardLoop does: the 360 deg view sequencer (app::View360: settle at
// rest, one scan, a 90 deg turn, four times), the base's PathFollower and
// VelocityLimiter (a waypoint path, or the view's quarter turns) and the
// motion watchdog (command_timeout_s after the last motion command; a view
// keeps itself alive). The limited twist moves world::DiffDriveRobot on the
// floor plan (exact arcs swept against the walls; a contact is counted as
// one collision event, as sim/hil's RobotBody does, stops the base and is
// reported as kFault for fault_reset_s, as the HIL drives fault on a wall). A scan
// is ray cast by world::SimulatedLaser from the true sensor pose, fitted by
// the onboard fit::ScanFitter and turned into the wire's LocalModel by
// app::to_local_model, with the odometry at the scan. Odometry is the true
// pose relative to the power-on pose (the HIL drives have no slip and no
// encoder noise by default), so the layout frame is the HIL's. A Status
// goes out every status_period_s.
// The onboard protective stop runs as in OnboardLoop: while the base moves
// a scan is cast every scan_period_s (the LMS's 37.5 scans/s) and checked
// by safety::ProtectiveField against the disc swept along the commanded
// motion (latency field_latency_s, the onboard loop's 66 ms); a return
// inside it cancels the motion (the limiter brakes to rest) and the Status
// says kStopped with kProtectiveStop, until a new command (a new
// command_id) whose first segment is clear in a fresh scan. In continuous
// mode (kSetContinuous, at kSetSpeedMode's scans_per_s, 5 by default) a
// scan's model is streamed (view_stop 0) at that rate while no view runs,
// as the onboard sensor server streams between a view's scans.
//
// Memory: one ServedScan and one LocalModel (about 14 KiB) plus the
// output vectors. Complexity per step: O(1) control plus, when a scan is
// due, O(beams) ray casts (and one fit for a view's scan).
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include "core/pose2.hpp"
#include "offboard_link/command.hpp"
#include "offboard_link/local_model.hpp"
#include "offboard_link/status.hpp"
#include "onboard/app/runtime_config.hpp"
#include "onboard/app/view_360.hpp"
#include "onboard/base/base_config.hpp"
#include "onboard/base/path_follower.hpp"
#include "onboard/base/velocity_limiter.hpp"
#include "onboard/fit/scan_fitter.hpp"
#include "onboard/safety/protective_field.hpp"
#include "onboard/sensor_server/served_scan.hpp"
#include "sim/world/diff_drive_robot.hpp"
#include "sim/world/simulated_laser.hpp"

namespace nbvscout::explore_bench {

struct SimulatedRobotParams {
  base::BaseConfig base;            // limits and follower (config/base.yaml)
  fit::FitParams fit;               // the onboard fitter
  app::SensingModel sensing;        // r, R, eta sent with every LocalModel
  core::Pose2 sensor_mount;         // the laser on the base, robot frame
  double fov_rad = 3.141592653589793;  // the scan's field of view, centred on the sensor's x axis
  std::uint16_t beams = 361;        // per scan (0.5 deg at 180 deg)
  double control_period_s = 0.02;   // the onboard base control cycle
  double status_period_s = 0.1;     // the onboard status task
  double command_timeout_s = 1.0;   // the motion watchdog
  double view_settle_s = 0.2;       // robot.yaml runtime.view_settle_s
  double view_scan_timeout_s = 3.0; // a view stop waits this long for its scan
  double fault_reset_s = 0.5;       // a collision faults the drives this long (the controller resets them)
  bool protective_stop = true;      // the onboard protective stop (onboard/safety)
  double protective_margin_m = 0.05;  // config/protective_stop.yaml margin_m
  double robot_radius_m = 0.25;     // the disc the field sweeps
  double scan_period_s = 1.0 / 37.5;  // the LMS 2xx at 0.5 deg, 500 kbaud
  double field_latency_s = 0.066;   // beam to braking: scan period + wire + intake tick + control cycle
  // Odometry error (none by default, as the HIL drives have no slip): the
  // encoders read every metre 1 + odometry_scale_error long and every
  // turn 1 + odometry_turn_error, and the heading creeps by
  // odometry_drift_rad_per_m per metre driven (a wheel diameter mismatch).
  double odometry_scale_error = 0.0;
  double odometry_turn_error = 0.0;
  double odometry_drift_rad_per_m = 0.0;
};

struct RobotOutput {
  std::vector<link::LocalModel> models;
  std::vector<link::Status> statuses;
  void clear() {
    models.clear();
    statuses.clear();
  }
};

class SimulatedRobot {
 public:
  // `body` must be placed at the power-on pose; `body` and `laser` must outlive the robot.
  SimulatedRobot(world::DiffDriveRobot& body, world::SimulatedLaser& laser, const SimulatedRobotParams& params);

  // A command from the base, taken at the current simulated time.
  void command(const link::Command& c);
  // One control cycle: time advances by control_period_s; what the link
  // would carry in that cycle is appended to `out`.
  void step(RobotOutput& out);

  [[nodiscard]] double time_s() const noexcept { return static_cast<double>(cycles_) * params_.control_period_s; }
  // The robot's pose in its odometry frame (the power-on pose is the origin).
  [[nodiscard]] core::Pose2 odometry() const noexcept;
  // The true pose in the odometry frame's coordinates (what odometry would read without error).
  [[nodiscard]] core::Pose2 true_odometry() const noexcept;
  [[nodiscard]] std::uint32_t collisions() const noexcept { return body_.contacts(); }  // contact events
  [[nodiscard]] bool view_active() const noexcept { return view_.active(); }
  [[nodiscard]] bool at_rest() const noexcept;
  [[nodiscard]] std::uint64_t models_sent() const noexcept { return model_seq_; }
  [[nodiscard]] bool protective_stop() const noexcept { return protective_stop_; }
  [[nodiscard]] std::uint32_t protective_stops() const noexcept { return protective_stops_; }
  [[nodiscard]] std::uint32_t protective_refusals() const noexcept { return protective_refusals_; }

 private:
  // `view`: the view's scan at its stop, else a streamed one (view_stop 0).
  void take_scan(RobotOutput& out, bool view);
  void cast(core::Scan& scan);
  void check_field();
  [[nodiscard]] bool release_protective_stop(const link::Command& c);
  [[nodiscard]] link::RobotState state() const noexcept;
  [[nodiscard]] bool faulted() const noexcept { return time_s() < fault_until_s_; }

  world::DiffDriveRobot& body_;
  world::SimulatedLaser& laser_;
  SimulatedRobotParams params_;
  core::Pose2 power_on_;
  core::Pose2 odometry_;     // integrated with the odometry error (params_.odometry_*)
  core::Pose2 last_truth_;   // true_odometry() when odometry_ was last integrated
  base::PathFollower follower_;
  base::VelocityLimiter limiter_;
  app::View360 view_;
  std::unique_ptr<fit::ScanFitter> fitter_;
  std::unique_ptr<sensor_server::ServedScan> scan_;
  std::unique_ptr<link::LocalModel> model_;
  std::uint64_t cycles_ = 0;
  std::uint64_t status_every_ = 5;
  double last_motion_s_ = -1.0e9;
  bool stopped_by_command_ = false;
  bool watchdog_tripped_ = false;
  double fault_until_s_ = -1.0;
  std::uint32_t model_seq_ = 0;
  bool continuous_ = false;
  double stream_period_s_ = 0.2;
  double next_stream_s_ = 0.0;
  safety::ProtectiveField field_;
  std::unique_ptr<core::Scan> field_scan_;
  std::vector<core::Vec2> field_points_;
  std::size_t field_count_ = 0;
  double next_field_scan_s_ = 0.0;
  bool protective_stop_ = false;
  std::uint32_t stop_command_id_ = 0;
  std::uint32_t last_motion_command_id_ = 0;
  std::uint32_t protective_stops_ = 0;
  std::uint32_t protective_refusals_ = 0;
};

}  // namespace nbvscout::explore_bench
