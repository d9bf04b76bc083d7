// The conversion of a fitted scan to what the radio link carries: a
// link::LocalModel (the polylines of the local model of Gonzalez-Banos et
// al. 1999, in the sensor frame, with the odometry pose at the scan's time
// and the sensing model alpha, r, R, eta). alpha is the scan's own field of
// view (angle_increment * (count - 1)); r, R and eta are the caller's
// (config/sensing.yaml). The polylines are copied in the fitter's order;
// one with under 2 vertices is left out, and the first that does not fit
// the model's capacity ends the copy (the rest is reported lost). The
// readings the fitter left out of every polyline (clusters too short to
// fit: a partition's end seen head-on, a table leg, a mixed pixel) are
// sent as apexes, the paper's small-object points: the first and the last
// reading of each run of consecutive discarded beams, up to kMaxApexes in
// bearing order (the rest are not sent). They claim no surface, but the
// base's rebuilt safe region must not reach past them: without them a thin
// wall seen end-on, its faces grazing, left f free through the wall.
// Each run of beams that saw no object within the laser's range (+inf,
// core/scan.hpp) is sent as an open sector, its bearings widened by half a
// beam spacing either side, up to kMaxOpenSectors in bearing order (the rest
// are not sent, which leaves the base's f smaller, never larger).
//
// It is one unit so that the robot program (onboard/app, on every fitted
// scan) and the offline tools (offboard/cli, replaying logs through the
// production input path) build the wire model the same way.
//
// Memory: none; the caller's LocalModel (4.6 KiB) is overwritten.
// Complexity: O(vertices + beams). noexcept, no allocation: safe in the onboard loop.
#pragma once

#include <cstdint>

#include "core/pose2.hpp"
#include "core/scan.hpp"
#include "offboard_link/local_model.hpp"
#include "onboard/fit/scan_fitter.hpp"

namespace nbvscout::fit_link {

// The sensing model's r, R and eta (the paper's; alpha comes from the scan).
struct SensingLimits {
  double min_range_m = 0.0;        // r
  double max_range_m = 8.0;        // R
  double max_incidence_rad = 1.0471975511965976;  // eta, 60 deg
};

// Fills `out` (model_seq 0: the link client numbers it). False if some
// polylines did not fit the LocalModel (the rest is kept).
[[nodiscard]] bool to_local_model(const core::Scan& scan, const fit::FitResult& fit, double stamp_s,
                                  const core::Pose2& odometry, const SensingLimits& sensing, std::uint8_t view_stop,
                                  link::LocalModel& out) noexcept;

}  // namespace nbvscout::fit_link
