#include "onboard/fit_link/fit_to_link.hpp"

#include <cmath>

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
  out.open_sector_count = 0;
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
  // Each run of consecutive discarded beams: its first and last readings.
  const auto apex = [&](std::uint16_t beam) {
    const double r = static_cast<double>(scan.range[beam]);
    const double b = scan.bearing(beam);
    static_cast<void>(out.add_apex(core::Point2f{static_cast<float>(r * std::cos(b)), static_cast<float>(r * std::sin(b))}));
  };
  const auto& discarded = fit.discarded;
  for (std::size_t i = 0; i < discarded.size();) {
    std::size_t e = i;
    while (e + 1 < discarded.size() && discarded[e + 1] == discarded[e] + 1) ++e;
    if (discarded[i] < scan.count && scan.valid(discarded[i])) apex(discarded[i]);
    if (e > i && discarded[e] < scan.count && scan.valid(discarded[e])) apex(discarded[e]);
    i = e + 1;
  }
  // Each run of beams with no object within range, widened by half a beam
  // spacing either side (a full model drops the rest: their beams then carry
  // no reading at the base, which only shrinks f).
  const double half = 0.5 * static_cast<double>(scan.angle_increment);
  for (std::size_t i = 0; i < scan.count; ++i) {
    if (!scan.beyond(i)) continue;
    std::size_t e = i;
    while (e + 1 < scan.count && scan.beyond(e + 1)) ++e;
    const link::OpenSector sector{static_cast<float>(scan.bearing(i) - half), static_cast<float>(scan.bearing(e) + half)};
    if (!out.add_open_sector(sector)) break;
    i = e;
  }
  return complete;
}

}  // namespace nbvscout::fit_link
