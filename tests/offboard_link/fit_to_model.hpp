// The onboard conversion a robot program makes before sending: a fitted
// scan (onboard/fit) to a link LocalModel. The link library itself must not
// depend on onboard/, so the tests and the bandwidth bench carry it.
#pragma once

#include <numbers>

#include "offboard_link/local_model.hpp"
#include "onboard/fit/scan_fitter.hpp"
#include "sim/carmen/carmen_log.hpp"

namespace nbvscout::link::test {

// The sensing model of the paper for a LMS 2xx scan: alpha = field of view,
// r and R = the fitter's valid range window, eta = 60 deg (the paper's value).
[[nodiscard]] inline bool to_local_model(const core::Scan& scan, const fit::FitResult& fit,
                                         const carmen::LaserRecord& rec, LocalModel& out) noexcept {
  out = LocalModel{};
  out.stamp_s = rec.timestamp;
  out.odometry = core::Pose2{rec.odom.x, rec.odom.y, rec.odom.theta};
  out.sensor = SensorParams{static_cast<double>(scan.angle_increment) * (scan.count - 1), 0.0,
                            carmen::kDefaultMaxValidRange, std::numbers::pi / 3.0};
  for (const fit::Polyline& p : fit.polylines) {
    const std::span<const core::Point2f> v = fit.vertices_of(p);
    std::array<core::Point2f, kMaxVertices> copy{};
    for (std::size_t i = 0; i < v.size(); ++i) copy[i] = core::Point2f{v[i].x, v[i].y};
    if (!out.add_polyline(std::span<const core::Point2f>(copy.data(), v.size()))) return false;
  }
  return true;
}

}  // namespace nbvscout::link::test
