#include "onboard/fit/vertex_refiner.hpp"

#include <cmath>

#include "onboard/fit/segment_distance.hpp"

namespace nbvscout::fit {

namespace {

// The line n . p = c, |n| = 1.
struct Line {
  double nx = 0.0;
  double ny = 1.0;
  double c = 0.0;
};

Line total_least_squares(std::span<const BeamPoint> points, std::size_t first, std::size_t last) noexcept {
  const double count = static_cast<double>(last - first + 1);
  double mx = 0.0;
  double my = 0.0;
  for (std::size_t k = first; k <= last; ++k) {
    mx += points[k].x;
    my += points[k].y;
  }
  mx /= count;
  my /= count;
  double sxx = 0.0;
  double sxy = 0.0;
  double syy = 0.0;
  for (std::size_t k = first; k <= last; ++k) {
    const double dx = points[k].x - mx;
    const double dy = points[k].y - my;
    sxx += dx * dx;
    sxy += dx * dy;
    syy += dy * dy;
  }
  const double direction = 0.5 * std::atan2(2.0 * sxy, sxx - syy);
  Line line{-std::sin(direction), std::cos(direction), 0.0};
  line.c = line.nx * mx + line.ny * my;
  return line;
}

Point2f project(const Line& l, double x, double y) noexcept {
  const double d = l.nx * x + l.ny * y - l.c;
  return Point2f{static_cast<float>(x - d * l.nx), static_cast<float>(y - d * l.ny)};
}

double segment_distance(const BeamPoint& p, const Point2f& a, const Point2f& b) noexcept {
  return distance_to_segment(p.x, p.y, a.x, a.y, b.x, b.y);
}

}  // namespace

bool polyline_within_bound(std::span<const BeamPoint> points, std::span<const std::uint16_t> breaks,
                           std::span<const Point2f> vertices, double epsilon_m) noexcept {
  const std::size_t n = breaks.size();
  if (n < 2 || vertices.size() < n) return false;
  for (std::size_t t = 0; t + 1 < n; ++t) {
    for (std::size_t k = breaks[t]; k <= breaks[t + 1]; ++k) {
      double d = segment_distance(points[k], vertices[t], vertices[t + 1]);
      if (k == breaks[t] && t > 0) d = std::min(d, segment_distance(points[k], vertices[t - 1], vertices[t]));
      if (k == breaks[t + 1] && t + 2 < n) {
        d = std::min(d, segment_distance(points[k], vertices[t + 1], vertices[t + 2]));
      }
      if (d > epsilon_m) return false;
    }
  }
  return true;
}

bool refine_vertices(std::span<const BeamPoint> points, std::span<const std::uint16_t> breaks,
                     double epsilon_m, std::span<Point2f> out) noexcept {
  const std::size_t n = breaks.size();
  if (n < 2 || out.size() < n) return false;
  constexpr double kMinSinAngle = 0.0348994967;  // sin(2 deg)
  Line previous = total_least_squares(points, breaks[0], breaks[1]);
  out[0] = project(previous, points[breaks[0]].x, points[breaks[0]].y);
  for (std::size_t t = 1; t + 1 < n; ++t) {
    const Line next = total_least_squares(points, breaks[t], breaks[t + 1]);
    const BeamPoint& p = points[breaks[t]];
    const double det = previous.nx * next.ny - previous.ny * next.nx;
    bool placed = false;
    if (std::abs(det) >= kMinSinAngle) {
      const double x = (previous.c * next.ny - previous.ny * next.c) / det;
      const double y = (previous.nx * next.c - previous.c * next.nx) / det;
      if (std::hypot(x - p.x, y - p.y) <= 2.0 * epsilon_m) {
        out[t] = Point2f{static_cast<float>(x), static_cast<float>(y)};
        placed = true;
      }
    }
    if (!placed) {
      const Point2f a = project(previous, p.x, p.y);
      const Point2f b = project(next, p.x, p.y);
      out[t] = Point2f{0.5F * (a.x + b.x), 0.5F * (a.y + b.y)};
    }
    previous = next;
  }
  out[n - 1] = project(previous, points[breaks[n - 1]].x, points[breaks[n - 1]].y);
  return polyline_within_bound(points, breaks, out.first(n), epsilon_m);
}

}  // namespace nbvscout::fit
