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

// The (u, v) chord test on points[first..last], in the run's own frame.
Worst worst_uv_deviation(std::span<const BeamPoint> points, std::size_t first, std::size_t last,
                         double epsilon) noexcept {
  Worst worst{0.0, (first + last) / 2};
  if (last <= first + 1) return worst;
  const double phi = 0.5 * (points[first].bearing + points[last].bearing) - std::numbers::pi / 2.0;
  const double c = std::cos(phi);
  const double s = std::sin(phi);
  auto rotate = [c, s](const BeamPoint& p, double& xr, double& yr) {
    xr = p.x * c + p.y * s;
    yr = -p.x * s + p.y * c;
  };
  double xi = 0.0;
  double yi = 0.0;
  double xj = 0.0;
  double yj = 0.0;
  rotate(points[first], xi, yi);
  rotate(points[last], xj, yj);
  // b*x + a*y = 1 through both end points.
  const double det = xi * yj - xj * yi;
  const double scale = std::hypot(xi, yi) * std::hypot(xj, yj);
  if (std::abs(det) <= 1e-9 * scale) {
    worst.ratio = 2.0;  // line through the sensor: no (a, b); split in the middle
    return worst;
  }
  const double b = (yj - yi) / det;
  const double a = (xi - xj) / det;
  const double norm = std::hypot(a, b);
  for (std::size_t k = first + 1; k < last; ++k) {
    double xk = 0.0;
    double yk = 0.0;
    rotate(points[k], xk, yk);
    if (yk <= 0.0) return Worst{2.0, k};  // cannot happen for a run under 180 deg
    const double u = xk / yk;
    const double v = 1.0 / yk;
    const double ratio = std::abs(v - a - b * u) / (epsilon * v * norm);
    if (ratio > worst.ratio) worst = Worst{ratio, k};
  }
  return worst;
}

// Exact (x, y) check of every segment; inserts a breakpoint at the worst
// point of a violating segment. Returns the new breakpoint count.
std::size_t enforce_exact_bound(std::span<const BeamPoint> points, double epsilon,
                                std::span<std::uint16_t> breaks, std::size_t n) noexcept {
  std::size_t t = 0;
  while (t + 1 < n) {
    const std::size_t i = breaks[t];
    const std::size_t j = breaks[t + 1];
    double worst = epsilon;
    std::size_t worst_k = 0;
    for (std::size_t k = i + 1; k < j; ++k) {
      const double d = distance_to_segment(points[k].x, points[k].y, points[i].x, points[i].y,
                                           points[j].x, points[j].y);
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

bool chord_within_bound(std::span<const BeamPoint> points, std::size_t first, std::size_t last,
                        double epsilon_m) noexcept {
  return worst_uv_deviation(points, first, last, epsilon_m).ratio <= 1.0;
}

std::size_t fit_breakpoints(std::span<const BeamPoint> points, double epsilon_m,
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

  // Merge: drop breakpoints whose neighbours' chord meets the bound.
  bool changed = true;
  while (changed) {
    changed = false;
    std::size_t t = 1;
    while (t + 1 < n) {
      if (chord_within_bound(points, breaks[t - 1], breaks[t + 1], epsilon_m)) {
        for (std::size_t q = t; q + 1 < n; ++q) breaks[q] = breaks[q + 1];
        --n;
        changed = true;
      } else {
        ++t;
      }
    }
  }
  return enforce_exact_bound(points, epsilon_m, breaks, n);
}

}  // namespace nbvscout::fit
