#include "onboard/fit/vertex_refiner.hpp"

#include "onboard/fit/segment_distance.hpp"

#include <algorithm>
#include <cmath>


namespace nbvscout::fit {

namespace {

// The line n . p = c, |n| = 1.
struct Line {
  double nx = 0.0;
  double ny = 1.0;
  double c = 0.0;
};

Line total_least_squares(std::span<const core::BeamPoint> points, std::size_t first, std::size_t last) noexcept {
  // One pass of sums about the first point (which keeps them well conditioned).
  const double ox = points[first].x;
  const double oy = points[first].y;
  double sx = 0.0;
  double sy = 0.0;
  double sxx = 0.0;
  double sxy = 0.0;
  double syy = 0.0;
  for (std::size_t k = first; k <= last; ++k) {
    const double dx = points[k].x - ox;
    const double dy = points[k].y - oy;
    sx += dx;
    sy += dy;
    sxx += dx * dx;
    sxy += dx * dy;
    syy += dy * dy;
  }
  const double count = static_cast<double>(last - first + 1);
  const double mx = sx / count;
  const double my = sy / count;
  sxx -= sx * mx;
  sxy -= sx * my;
  syy -= sy * my;
  // The normal is the eigenvector of the scatter matrix with the smaller
  // eigenvalue; take whichever of the two closed forms is better conditioned.
  const double half_diff = 0.5 * (sxx - syy);
  const double root = std::sqrt(half_diff * half_diff + sxy * sxy);
  const double small = 0.5 * (sxx + syy) - root;
  double nx = sxy;
  double ny = small - sxx;
  if (std::abs(sxx - small) < std::abs(syy - small)) {
    nx = small - syy;
    ny = sxy;
  }
  const double norm = std::sqrt(nx * nx + ny * ny);
  Line line;
  if (norm > 0.0) {
    line.nx = nx / norm;
    line.ny = ny / norm;
  } else {  // all points equal: any line through them
    line.nx = 1.0;
    line.ny = 0.0;
  }
  line.c = line.nx * (mx + ox) + line.ny * (my + oy);
  return line;
}

core::Point2f project(const Line& l, double x, double y) noexcept {
  const double d = l.nx * x + l.ny * y - l.c;
  return core::Point2f{static_cast<float>(x - d * l.nx), static_cast<float>(y - d * l.ny)};
}

}  // namespace

bool polyline_within_bound(std::span<const core::BeamPoint> points, std::span<const std::uint16_t> breaks,
                           std::span<const core::Point2f> vertices, double epsilon_m) noexcept {
  const std::size_t n = breaks.size();
  if (n < 2 || vertices.size() < n) return false;
  const double limit = epsilon_m * epsilon_m;
  // Each point against its own segment; a breakpoint may instead be within
  // the bound of the segment before it.
  bool pending_break = false;  // the last point of the previous segment failed it
  for (std::size_t t = 0; t + 1 < n; ++t) {
    const SegmentProbe segment(vertices[t].x, vertices[t].y, vertices[t + 1].x, vertices[t + 1].y);
    if (pending_break && segment.squared_distance(points[breaks[t]].x, points[breaks[t]].y) > limit) return false;
    if (!pending_break && t == 0 && segment.squared_distance(points[breaks[0]].x, points[breaks[0]].y) > limit) return false;
    for (std::size_t k = breaks[t] + 1u; k < breaks[t + 1]; ++k) {
      if (segment.squared_distance(points[k].x, points[k].y) > limit) return false;
    }
    pending_break = segment.squared_distance(points[breaks[t + 1]].x, points[breaks[t + 1]].y) > limit;
  }
  return !pending_break;
}

bool refine_vertices(std::span<const core::BeamPoint> points, std::span<const std::uint16_t> breaks,
                     double epsilon_m, std::span<core::Point2f> out) noexcept {
  const std::size_t n = breaks.size();
  if (n < 2 || out.size() < n) return false;
  constexpr double kMinSinAngle = 0.0348994967;  // sin(2 deg)
  Line previous = total_least_squares(points, breaks[0], breaks[1]);
  out[0] = project(previous, points[breaks[0]].x, points[breaks[0]].y);
  for (std::size_t t = 1; t + 1 < n; ++t) {
    const Line next = total_least_squares(points, breaks[t], breaks[t + 1]);
    const core::BeamPoint& p = points[breaks[t]];
    const double det = previous.nx * next.ny - previous.ny * next.nx;
    bool placed = false;
    if (std::abs(det) >= kMinSinAngle) {
      const double x = (previous.c * next.ny - previous.ny * next.c) / det;
      const double y = (previous.nx * next.c - previous.c * next.nx) / det;
      if ((x - p.x) * (x - p.x) + (y - p.y) * (y - p.y) <= 4.0 * epsilon_m * epsilon_m) {
        out[t] = core::Point2f{static_cast<float>(x), static_cast<float>(y)};
        placed = true;
      }
    }
    if (!placed) {
      const core::Point2f a = project(previous, p.x, p.y);
      const core::Point2f b = project(next, p.x, p.y);
      out[t] = core::Point2f{0.5F * (a.x + b.x), 0.5F * (a.y + b.y)};
    }
    previous = next;
  }
  out[n - 1] = project(previous, points[breaks[n - 1]].x, points[breaks[n - 1]].y);
  return polyline_within_bound(points, breaks, out.first(n), epsilon_m);
}

}  // namespace nbvscout::fit
