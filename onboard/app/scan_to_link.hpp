// The onboard conversion of a served scan to what the radio link carries:
// a LocalModel (built by onboard/fit_link, the one conversion the offline
// tools replay too: the polylines of the local model of Gonzalez-Banos et al.
// 1999, in the sensor frame, with the odometry pose at the scan's time and
// the sensing model alpha, r, R, eta) and, when the base asks, a RawScan.
// alpha is the scan's own field of view; r, R and eta come from
// config/robot.yaml (sensing:). The readings the fitter left out of every
// polyline go as apexes (fit_to_link.hpp). view_stop tells the base which stop of a
// 360-degree view the scan is (1..4), 0 for any other scan.
//
// Memory: none; the caller's LocalModel (4.6 KiB) and RawScan (1.6 KiB) are
// overwritten. O(vertices) and O(beams).
#pragma once

#include "core/pose2.hpp"
#include "offboard_link/local_model.hpp"
#include "offboard_link/raw_scan.hpp"
#include "onboard/app/runtime_config.hpp"
#include "onboard/sensor_server/served_scan.hpp"

namespace nbvscout::app {

// False if some polylines did not fit the LocalModel (the rest is kept).
[[nodiscard]] bool to_local_model(const sensor_server::ServedScan& scan, const core::Pose2& pose,
                                  const SensingModel& sensing, std::uint8_t view_stop,
                                  link::LocalModel& out) noexcept;

void to_raw_scan(const sensor_server::ServedScan& scan, const core::Pose2& pose, link::RawScan& out) noexcept;

}  // namespace nbvscout::app
