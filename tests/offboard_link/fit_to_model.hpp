// The onboard conversion a robot program makes before sending (onboard/fit_link),
// with the sensing model of a CARMEN log's scan, for the link's data tests
// and the bandwidth bench.
#pragma once

#include <numbers>

#include "offboard_link/local_model.hpp"
#include "onboard/fit/scan_fitter.hpp"
#include "onboard/fit_link/fit_to_link.hpp"
#include "offboard/carmen/carmen_log.hpp"

namespace nbvscout::link::test {

// The sensing model of the paper for a LMS 2xx scan: alpha = field of view,
// r and R = the fitter's valid range window, eta = 60 deg (the paper's value).
[[nodiscard]] inline bool to_local_model(const core::Scan& scan, const fit::FitResult& fit,
                                         const carmen::LaserRecord& rec, LocalModel& out) noexcept {
  out = LocalModel{};
  return fit_link::to_local_model(scan, fit, rec.timestamp, core::Pose2{rec.odom.x, rec.odom.y, rec.odom.theta},
                                  fit_link::SensingLimits{0.0, carmen::kDefaultMaxValidRange, std::numbers::pi / 3.0},
                                  0, out);
}

}  // namespace nbvscout::link::test
