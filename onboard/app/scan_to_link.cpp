#include "onboard/app/scan_to_link.hpp"

#include <algorithm>

namespace nbvscout::app {

bool to_local_model(const sensor_server::ServedScan& scan, const core::Pose2& pose, const SensingModel& sensing,
                    std::uint8_t view_stop, link::LocalModel& out) noexcept {
  const core::Scan& s = scan.raw.scan;
  out.model_seq = 0;
  out.stamp_s = static_cast<double>(scan.raw.stamp_ns) * 1e-9;
  out.odometry = core::Pose2{pose.x, pose.y, pose.theta};
  out.sensor = link::SensorParams{s.count > 1 ? static_cast<double>(s.angle_increment) * (s.count - 1) : 0.0,
                                  sensing.min_range_m, sensing.max_range_m, sensing.max_incidence_rad};
  out.view_stop = view_stop;
  out.polyline_count = 0;
  out.vertex_count = 0;
  out.apex_count = 0;
  bool complete = true;
  for (const fit::Polyline& p : scan.fit.polylines) {
    const auto v = scan.fit.vertices_of(p);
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

void to_raw_scan(const sensor_server::ServedScan& scan, const core::Pose2& pose, link::RawScan& out) noexcept {
  const core::Scan& s = scan.raw.scan;
  out.stamp_s = static_cast<double>(scan.raw.stamp_ns) * 1e-9;
  out.odometry = core::Pose2{pose.x, pose.y, pose.theta};
  out.angle_min = s.angle_min;
  out.angle_increment = s.angle_increment;
  out.count = static_cast<std::uint16_t>(std::min<std::size_t>(s.count, link::kMaxRawBeams));
  for (std::size_t i = 0; i < out.count; ++i) out.range[i] = s.range[i];
}

}  // namespace nbvscout::app
