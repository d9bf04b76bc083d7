// The runtime:, sensing: and protective_stop: sections of config/robot.yaml,
// in SI units: how the onboard loop runs (timer tick, real-time requests,
// queue sizes, shutdown and 360-degree-view timing), the sensing model (the
// paper's r, R and eta; alpha comes from each scan) sent with every
// LocalModel, and the protective stop's geometry (config/protective_stop.yaml).
// robot.yaml must give every key (robot_config.hpp); the initial values
// here are for code that builds a configuration itself (tests).
//
// Memory: plain data, about 100 bytes plus the lock directory's path.
#pragma once

#include <cstddef>
#include <filesystem>

#include "core/pose2.hpp"

namespace nbvscout::app {

struct RuntimeConfig {
  double tick_period_s = 0.005;  // timerfd period; divides every timer-released task's period
  bool sched_fifo = false;       // ask for SCHED_FIFO (carries on with a warning if refused)
  int sched_priority = 50;       // 1..99
  bool mlockall = false;         // lock all pages (carries on with a warning if refused)
  int cpu = -1;                  // pin the loop to this CPU, -1: any
  std::size_t scan_queue = 8;    // scans between intake and fit, 1..16
  double stop_timeout_s = 2.0;   // SIGINT/SIGTERM: longest wait for the base to stand still
  double view_settle_s = 0.2;    // 360-degree view: rest before each of its four scans
  std::filesystem::path lock_dir = "/run/lock";  // the serial device's and the CAN node set's lock files
};

struct SensingModel {
  double min_range_m = 0.0;          // r: shorter returns are not trusted
  double max_range_m = 8.0;          // R: the LMS 2xx in mm mode reaches 8.18 m
  double max_incidence_rad = 1.0471975511965976; // eta: most grazing incidence still trusted (60 deg, config/sensing.yaml)
};

struct ProtectiveStopConfig {
  double robot_radius_m = 0.25;  // the disc that collides (config/robot_geometry.yaml radius_m)
  core::Pose2 sensor_mount{};    // the laser's pose on the base (robot_geometry.yaml sensor_mount)
  double margin_m = 0.05;        // clearance kept at rest beyond the stopping distance, >= 0
};

}  // namespace nbvscout::app
