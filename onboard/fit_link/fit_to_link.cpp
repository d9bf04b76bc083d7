#include "onboard/fit_link/fit_to_link.hpp"

namespace nbvscout::fit_link {

bool to_local_model(const core::Scan& scan, const fit::FitResult& fit, double stamp_s, const core::Pose2& odometry,
                    const SensingLimits& sensing, std::uint8_t view_stop, link::LocalModel& out) noexcept {
  out.model_seq = 0;
  out.stamp_s = stamp_s;
  out.odometry = core::Pose2{odometry.x, odometry.y, odometry.theta};
  out.sensor = link::SensorParams{scan.count > 1 ? static_cast<double>(scan.angle_increment) * (scan.count - 1) : 0.0,
                                  sensing.min_range_m, sensing.max_range_m, sensing.max_incidence_rad};
  out.view_stop = view_stop;
  out.polyline_count = 0;
  out.vertex_count = 0;
  out.apex_count = 0;
  bool complete = true;
  for (const fit::Polyline& p : fit.polylines) {
    const auto v = fit.vertices_of(p);
    if (v.size() < 2) continue;
    if (out.polyline_count == link::kMaxPolylines || out.vertex_count + v.size() > link::kMaxVertices) {
      complete = false;
      break;
    }
    out.polyline_vertices[out.polyline_count++] = static_cast<std::uint16_t>(v.size());
    for (const core::Point2f& q : v) out.vertices[out.vertex_count++] = core::Point2f{q.x, q.y};
  }
  return complete;
}

}  // namespace nbvscout::fit_link
