// ExplorerParams: how the offboard NBV process drives the robot through an
// exploration (ExplorationSession), from config/offboard.yaml's
// `explorer:` section (units in the key names). validate() names the first
// bad value.
//
// Memory: a plain aggregate. Complexity: validate() O(1).
#pragma once

#include <cstdint>
#include <string>
#include <string_view>

#include "core/pose2.hpp"

namespace nbvscout::explorer {

struct ExplorerParams {
  double resend_period_s = 0.4;       // the remaining path is sent again this often (< the robot's 1 s watchdog)
  double arrival_tolerance_m = 0.15;  // at the goal when the odometry is this close to it
  double waypoint_pass_m = 0.05;      // a waypoint this close to the odometry is passed (left out of resends); <= half the path clearance
  double goal_timeout_s = 30.0;       // a goal not reached in this time, plus twice the path at cruise speed, is given up
  double stop_grace_s = 2.0;          // kStopped / kFault this long after a path was sent fails the goal
  double view_timeout_s = 40.0;       // a 360 deg view not finished in this time is sent again
  double view_rate_rad_s = 1.2;       // turn rate asked for between the view's scans
  double cruise_speed_m_s = 0.5;      // per-waypoint speed sent with the path
  std::uint32_t max_views = 200;      // stop after this many 360 deg views
  std::uint32_t max_failed_in_row = 5;  // this many goals given up in a row ends the run ("stuck")
  // A new robot boot (its odometry frame restarted): a 360 deg view is
  // aligned with no odometry prior, any heading, within relocalise_window_m
  // of the last known pose, against the views merged nearest it; it is
  // accepted when reliable and matching at least relocalise_min_quality of
  // its usable length. relocalise_attempts views failing that end the run.
  double relocalise_window_m = 1.5;
  double relocalise_min_quality = 0.4;
  std::uint32_t relocalise_attempts = 3;
  double path_record_m = 0.2;         // path_m is journaled each time it grows this much
  // Odometry's translation uncertainty from one stop of a 360 deg view to
  // the next: the base turns in place, and its centre moves a few
  // millimetres. It weighs odometry against the lines' and real ends' in a
  // degenerate direction (a corridor's axis), where the default,
  // alignment.prior_translation_sigma_m, is a whole step's.
  double view_turn_translation_sigma_m = 0.01;
  // Tracking while driving: the robot streams a scan's local model
  // (continuous mode, 5 scans/s) and each one that arrives while it drives
  // to a goal is aligned with the layout (not merged). One that is reliable
  // and matches at least track_min_quality of its usable length moves the
  // estimate, and so the transform the path is sent with: the next view's
  // prior is then a fraction of a second of odometry old, not a whole
  // drive's.
  // The alignment is fused with the estimate by their uncertainties: the
  // estimate's sigma is track_sigma_m and track_sigma_rad at a merged stop,
  // and grows by track_sigma_per_m and track_sigma_rad_per_m per metre
  // driven and track_sigma_rad_per_rad per radian turned (the base's
  // odometry error); the alignment's is its matched lines' information.
  bool track_while_driving = true;
  double track_min_quality = 0.3;
  double track_sigma_m = 0.01;
  double track_sigma_rad = 0.005;
  double track_sigma_per_m = 0.02;
  double track_sigma_rad_per_m = 0.0175;
  double track_sigma_rad_per_rad = 0.02;
  // An alignment whose innovation's chi-square (3 degrees of freedom at
  // most) exceeds this disagrees with odometry beyond both uncertainties and
  // is left out: 11.34 is the 99 % quantile.
  double track_gate_chi2 = 11.34;
  double beam_increment_rad = 0.008726646259971648;  // bearings at which received polylines are cast (0.5 deg)
  core::Pose2 sensor_mount;         // the laser's pose on the base, robot frame (m, rad)
};

// Empty when valid, else what is wrong.
[[nodiscard]] std::string_view validate(const ExplorerParams& p) noexcept;

// The explorer against the planner's path clearance (nbv::PathParams::
// clearance_m). A waypoint is a corner of a path that keeps half that
// clearance beyond the robot's radius from F's walls; dropping it while the
// robot is still waypoint_pass_m short sends the robot straight on to the
// next one, cutting the corner by up to that much. More than the half
// clearance brings the disc onto the corner's wall (the protective stop then
// holds the robot there). Empty when consistent, else what is wrong.
[[nodiscard]] std::string validate_with_path_clearance(const ExplorerParams& p, double clearance_m);

}  // namespace nbvscout::explorer
