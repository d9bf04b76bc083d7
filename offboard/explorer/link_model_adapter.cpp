#include "offboard/explorer/link_model_adapter.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "offboard/layout/local_model_builder.hpp"

namespace nbvscout::explorer {

namespace {

// Distance along the unit ray (c, s) from the origin to segment a-b, or infinity.
double ray_hit(double c, double s, core::Point2f a, core::Point2f b) {
  const double ax = a.x;
  const double ay = a.y;
  const double ex = static_cast<double>(b.x) - ax;
  const double ey = static_cast<double>(b.y) - ay;
  const double den = c * ey - s * ex;
  if (std::abs(den) < 1e-12) return std::numeric_limits<double>::infinity();
  const double t = (ax * ey - ay * ex) / den;  // along the ray
  const double u = (ax * s - ay * c) / den;    // along the segment
  if (t <= 0.0 || u < -1e-9 || u > 1.0 + 1e-9) return std::numeric_limits<double>::infinity();
  return t;
}

}  // namespace

LinkModelAdapter::LinkModelAdapter(const layout::LocalModelParams& params, double beam_increment_rad)
    : params_(params),
      increment_(beam_increment_rad),
      scan_(std::make_unique<core::Scan>()),
      fit_(std::make_unique<fit::FitResult>()) {}

bool LinkModelAdapter::convert(const link::LocalModel& in, layout::LocalModel& out) {
  out = layout::LocalModel{};
  out.stamp_s = in.stamp_s;
  const link::SensorParams& sp = in.sensor;
  if (!(sp.fov_rad > 0.0) || !(sp.max_range_m > sp.min_range_m) || sp.min_range_m < 0.0 ||
      !(sp.max_incidence_rad > 0.0) || !(increment_ > 0.0)) {
    return false;
  }
  const double wanted = std::floor(sp.fov_rad / increment_ + 1e-9) + 1.0;
  const auto count = static_cast<std::uint16_t>(std::clamp(wanted, 2.0, static_cast<double>(core::kMaxBeams)));
  core::Scan& scan = *scan_;
  scan.stamp_s = in.stamp_s;
  scan.count = count;
  scan.angle_increment = static_cast<float>(sp.fov_rad / static_cast<double>(count - 1));
  scan.angle_min = static_cast<float>(-0.5 * sp.fov_rad);
  fit::FitResult& fit = *fit_;
  fit.clear();
  std::size_t sector = 0;
  for (std::size_t i = 0; i < count; ++i) {
    const double bearing = scan.bearing(i);
    const double c = std::cos(bearing);
    const double s = std::sin(bearing);
    double best = std::numeric_limits<double>::infinity();
    std::size_t v = 0;
    for (std::size_t p = 0; p < in.polyline_count; ++p) {
      const std::size_t n = in.polyline_vertices[p];
      for (std::size_t k = 0; k + 1 < n; ++k) best = std::min(best, ray_hit(c, s, in.vertices[v + k], in.vertices[v + k + 1]));
      v += n;
    }
    // Open sectors are increasing and disjoint, and so are the bearings.
    while (sector < in.open_sector_count && static_cast<double>(in.open_sectors[sector].end_rad) <= bearing) ++sector;
    const bool open = sector < in.open_sector_count && static_cast<double>(in.open_sectors[sector].begin_rad) <= bearing;
    if (!std::isfinite(best)) {
      scan.range[i] = open ? std::numeric_limits<float>::infinity() : std::numeric_limits<float>::quiet_NaN();
    } else if (best >= sp.max_range_m) {
      scan.range[i] = std::numeric_limits<float>::infinity();
    } else {
      scan.range[i] = core::sanitize_range(best, sp.min_range_m, sp.max_range_m);
    }
  }
  const double lo = scan.angle_min;
  const double step = scan.angle_increment;
  // An apex is a reading on the beam nearest its bearing, unless a polyline is nearer there.
  for (std::size_t a = 0; a < in.apex_count; ++a) {
    const double x = in.apexes[a].x;
    const double y = in.apexes[a].y;
    const double i = std::round((std::atan2(y, x) - lo) / step);
    if (!(i >= 0.0 && i <= static_cast<double>(count - 1))) continue;
    const auto beam = static_cast<std::size_t>(i);
    const double range = std::hypot(x, y);
    if (range >= sp.max_range_m) {
      if (!scan.valid(beam)) scan.range[beam] = std::numeric_limits<float>::infinity();
      continue;
    }
    const float r = core::sanitize_range(range, sp.min_range_m, sp.max_range_m);
    if (std::isfinite(r) && !(scan.valid(beam) && scan.range[beam] <= r)) scan.range[beam] = r;
  }
  for (std::size_t i = 0; i < count; ++i) {
    if (scan.valid(i)) ++fit.valid_beams;
  }
  std::size_t v = 0;
  for (std::size_t p = 0; p < in.polyline_count; ++p) {
    const std::size_t n = in.polyline_vertices[p];
    const core::Point2f first = in.vertices[v];
    const core::Point2f last = in.vertices[v + n - 1];
    const double b0 = std::atan2(first.y, first.x);
    const double b1 = std::atan2(last.y, last.x);
    const double i0 = std::clamp(std::ceil((b0 - lo) / step - 1e-6), 0.0, static_cast<double>(count - 1));
    const double i1 = std::clamp(std::floor((b1 - lo) / step + 1e-6), 0.0, static_cast<double>(count - 1));
    if (i1 >= i0 && fit.polylines.size() < fit.polylines.capacity() &&
        fit.vertices.size() + n <= fit.vertices.capacity()) {
      fit::Polyline line;
      line.first_beam = static_cast<std::uint16_t>(i0);
      line.last_beam = static_cast<std::uint16_t>(i1);
      line.vertex_begin = static_cast<std::uint16_t>(fit.vertices.size());
      line.vertex_count = static_cast<std::uint16_t>(n);
      for (std::size_t k = 0; k < n; ++k) (void)fit.vertices.push_back(core::Point2f{in.vertices[v + k].x, in.vertices[v + k].y});
      (void)fit.polylines.push_back(line);
    }
    v += n;
  }
  layout::SensingModel sensing{sp.fov_rad, sp.min_range_m, sp.max_range_m, sp.max_incidence_rad};
  layout::LocalModelBuilder builder(sensing, params_);
  builder.build(scan, fit, out);
  return true;
}

}  // namespace nbvscout::explorer
