#include "onboard/fit/uv_split_fitter.hpp"

#include <cmath>
#include <numbers>

#include "onboard/fit/segment_distance.hpp"

namespace nbvscout::fit {

namespace {

struct Worst {
  double ratio = 0.0;  // |dv| / e; > 1 violates the bound
  std::size_t index = 0;
};

// The (u, v) chord test on points[first..last]. In a frame rotated so the
// run faces the sensor, every interior point has 1/v = r sin(theta) > 0, and
// the paper's bound |v - a - b*u| <= epsilon * v * sqrt(a^2 + b^2) multiplied
// through by 1/v reads |1 - b*x - a*y| <= epsilon * sqrt(a^2 + b^2). Both
// sides are invariant under the rotation (it maps (a, b) with the points), so
// the test runs on sensor-frame coordinates: no trigonometry, no division per
// point. The ratio returned is the point's distance to the chord's line over
// epsilon.
// The chord's line b*x + a*y = 1 through points[first] and points[last],
// and the bound epsilon * sqrt(a^2 + b^2) on |1 - b*x - a*y|. False when the
// line passes through the sensor (end bearings 180 deg apart): no (a, b).
struct ChordLine {
  double a = 0.0;
  double b = 0.0;
  double bound = 0.0;
};

bool chord_line(const core::BeamPoint& pi, const core::BeamPoint& pj, double epsilon, ChordLine& line) noexcept {
  const double det = pi.x * pj.y - pj.x * pi.y;
  if (std::abs(det) <= 1e-9 * pi.r * pj.r || pj.bearing - pi.bearing >= std::numbers::pi) return false;
  line.b = (pj.y - pi.y) / det;
  line.a = (pi.x - pj.x) / det;
  line.bound = epsilon * std::sqrt(line.a * line.a + line.b * line.b);
  return true;
}

Worst worst_uv_deviation(std::span<const core::BeamPoint> points, std::size_t first, std::size_t last,
                         double epsilon) noexcept {
  Worst worst{0.0, (first + last) / 2};
  if (last <= first + 1) return worst;
  ChordLine line;
  if (!chord_line(points[first], points[last], epsilon, line)) {
    worst.ratio = 2.0;  // split in the middle
    return worst;
  }
  double worst_dev = 0.0;
  for (std::size_t k = first + 1; k < last; ++k) {
    const double dev = std::abs(1.0 - line.b * points[k].x - line.a * points[k].y);
    if (dev > worst_dev) {
      worst_dev = dev;
      worst.index = k;
    }
  }
  worst.ratio = worst_dev / line.bound;
  return worst;
}

// Exact (x, y) check of every segment; inserts a breakpoint at the worst
// point of a violating segment. Returns the new breakpoint count.
std::size_t enforce_exact_bound(std::span<const core::BeamPoint> points, double epsilon,
                                std::span<std::uint16_t> breaks, std::size_t n) noexcept {
  std::size_t t = 0;
  while (t + 1 < n) {
    const std::size_t i = breaks[t];
    const std::size_t j = breaks[t + 1];
    double worst = epsilon * epsilon;
    std::size_t worst_k = 0;
    const SegmentProbe segment(points[i].x, points[i].y, points[j].x, points[j].y);
    for (std::size_t k = i + 1; k < j; ++k) {
      const double d = segment.squared_distance(points[k].x, points[k].y);
      if (d > worst) {
        worst = d;
        worst_k = k;
      }
    }
    if (worst_k == 0 || n == breaks.size()) {
      ++t;
      continue;
    }
    for (std::size_t m = n; m > t + 1; --m) breaks[m] = breaks[m - 1];
    breaks[t + 1] = static_cast<std::uint16_t>(worst_k);
    ++n;
  }
  return n;
}

}  // namespace

bool chord_within_bound(std::span<const core::BeamPoint> points, std::size_t first, std::size_t last,
                        double epsilon_m) noexcept {
  if (last <= first + 1) return true;
  ChordLine line;
  if (!chord_line(points[first], points[last], epsilon_m, line)) return false;
  for (std::size_t k = first + 1; k < last; ++k) {
    if (std::abs(1.0 - line.b * points[k].x - line.a * points[k].y) > line.bound) return false;
  }
  return true;
}

std::size_t fit_breakpoints(std::span<const core::BeamPoint> points, double epsilon_m,
                            std::span<std::uint16_t> breaks, std::span<IndexRange> stack) noexcept {
  const std::size_t m = points.size();
  if (m < 2 || breaks.size() < m || stack.size() < m) return 0;

  // Split, depth first and left first, so breakpoints come out in order.
  std::size_t n = 0;
  std::size_t top = 0;
  breaks[n++] = 0;
  stack[top++] = IndexRange{0, static_cast<std::uint16_t>(m - 1)};
  while (top > 0) {
    const IndexRange r = stack[--top];
    const Worst w = worst_uv_deviation(points, r.first, r.last, epsilon_m);
    if (w.ratio <= 1.0) {
      breaks[n++] = r.last;
      continue;
    }
    const auto k = static_cast<std::uint16_t>(w.index);
    stack[top++] = IndexRange{k, r.last};
    stack[top++] = IndexRange{r.first, k};
  }

  // Merge: drop breakpoints whose neighbours' chord meets the bound. After a
  // removal the previous breakpoint's chord has changed, so step back one.
  std::size_t t = 1;
  while (t + 1 < n) {
    if (chord_within_bound(points, breaks[t - 1], breaks[t + 1], epsilon_m)) {
      for (std::size_t q = t; q + 1 < n; ++q) breaks[q] = breaks[q + 1];
      --n;
      if (t > 1) --t;
    } else {
      ++t;
    }
  }
  return enforce_exact_bound(points, epsilon_m, breaks, n);
}

}  // namespace nbvscout::fit
