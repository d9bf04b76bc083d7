#include "offboard/layout/edge_fuser.hpp"

#include <algorithm>
#include <cmath>

#include "offboard/layout/millimetres.hpp"

namespace nbvscout::layout {

namespace {

// Distance (mm) from p to the segment a-b.
double distance_mm(const ClipperLib::IntPoint& p, const ClipperLib::IntPoint& a, const ClipperLib::IntPoint& b) {
  const double dx = static_cast<double>(b.X - a.X);
  const double dy = static_cast<double>(b.Y - a.Y);
  const double px = static_cast<double>(p.X - a.X);
  const double py = static_cast<double>(p.Y - a.Y);
  const double len2 = dx * dx + dy * dy;
  double t = 0.0;
  if (len2 > 0.0) t = std::clamp((px * dx + py * dy) / len2, 0.0, 1.0);
  return std::hypot(px - t * dx, py - t * dy);
}

// 1 - cos of the turn at b (0 straight, 2 a full reversal).
double turn(const ClipperLib::IntPoint& a, const ClipperLib::IntPoint& b, const ClipperLib::IntPoint& c) {
  const double ux = static_cast<double>(b.X - a.X);
  const double uy = static_cast<double>(b.Y - a.Y);
  const double vx = static_cast<double>(c.X - b.X);
  const double vy = static_cast<double>(c.Y - b.Y);
  const double d = std::hypot(ux, uy) * std::hypot(vx, vy);
  return d > 0.0 ? 1.0 - (ux * vx + uy * vy) / d : 0.0;
}

}  // namespace

EdgeFuser::EdgeFuser(double solid_tolerance_m, double free_tolerance_m) noexcept
    : solid_tol_mm_(solid_tolerance_m * kMillimetresPerMetre), free_tol_mm_(free_tolerance_m * kMillimetresPerMetre) {}

std::size_t EdgeFuser::fuse(LabelledRing& ring) {
  const std::size_t n = ring.size();
  if (n < 4) return 0;
  const auto& P = ring.path;
  const auto& L = ring.labels;
  std::size_t start = n;
  for (std::size_t i = 0; i < n && start == n; ++i) {
    if (L[(i + n - 1) % n] != L[i]) start = i;
  }
  if (start == n) {
    double sharpest = -1.0;
    for (std::size_t i = 0; i < n; ++i) {
      const double t = turn(P[(i + n - 1) % n], P[i], P[(i + 1) % n]);
      if (t > sharpest) {
        sharpest = t;
        start = i;
      }
    }
  }
  scratch_.path.clear();
  scratch_.labels.clear();
  std::size_t anchor = 0;  // offsets from start
  while (anchor < n) {
    const EdgeLabel label = L[(start + anchor) % n];
    const double tol = label == EdgeLabel::kSolid ? solid_tol_mm_ : free_tol_mm_;
    const auto at = [&](std::size_t k) -> const ClipperLib::IntPoint& { return P[(start + k) % n]; };
    std::size_t end = anchor + 1;  // the run anchor..end always holds one edge
    while (end < n && end - anchor < kMaxRun && L[(start + end) % n] == label) {
      const std::size_t candidate = end + 1;
      bool ok = true;
      for (std::size_t k = anchor + 1; k < candidate && ok; ++k) {
        ok = distance_mm(at(k), at(anchor), at(candidate)) <= tol;
      }
      if (!ok) break;
      end = candidate;
    }
    scratch_.path.push_back(at(anchor));
    scratch_.labels.push_back(label);
    anchor = end;
  }
  const std::size_t removed = n - scratch_.path.size();
  if (scratch_.path.size() < 3) return 0;
  ring.path.swap(scratch_.path);
  ring.labels.swap(scratch_.labels);
  return removed;
}

}  // namespace nbvscout::layout
