#include "offboard/layout/safe_region.hpp"

#include <algorithm>
#include <cmath>

#include "offboard/layout/millimetres.hpp"

namespace nbvscout::layout {

std::size_t SafeRegion::edge_count() const noexcept {
  std::size_t n = 0;
  for (const LabelledRing& r : rings) n += r.size();
  return n;
}

std::size_t SafeRegion::solid_edge_count() const noexcept {
  std::size_t n = 0;
  for (const LabelledRing& r : rings) n += static_cast<std::size_t>(std::count(r.labels.begin(), r.labels.end(), EdgeLabel::kSolid));
  return n;
}

double SafeRegion::area_m2() const noexcept {
  double a = 0.0;
  for (const LabelledRing& r : rings) a += ClipperLib::Area(r.path);
  return a / (kMillimetresPerMetre * kMillimetresPerMetre);
}

void SafeRegion::solid_segments(double min_length_m, std::vector<ModelSegment>& out) const {
  for (const LabelledRing& r : rings) {
    const std::size_t n = r.size();
    for (std::size_t i = 0; i < n; ++i) {
      if (r.labels[i] != EdgeLabel::kSolid) continue;
      ModelSegment s;
      s.a = to_m(r.path[i]);
      s.b = to_m(r.next(i));
      if (norm(s.b - s.a) < min_length_m) continue;
      s.a_terminal = r.labels[(i + n - 1) % n] == EdgeLabel::kFree;
      s.b_terminal = r.labels[(i + 1) % n] == EdgeLabel::kFree;
      out.push_back(s);
    }
  }
}

ClipperLib::Paths SafeRegion::paths() const {
  ClipperLib::Paths p;
  p.reserve(rings.size());
  for (const LabelledRing& r : rings) p.push_back(r.path);
  return p;
}

ClipperLib::Paths SafeRegion::shrunk(double radius_m) const {
  ClipperLib::Paths out;
  if (radius_m <= 0.0) return paths();
  ClipperLib::ClipperOffset offset(2.0);
  offset.AddPaths(paths(), ClipperLib::jtMiter, ClipperLib::etClosedPolygon);
  offset.Execute(out, -radius_m * kMillimetresPerMetre);
  return out;
}

TerminationReport SafeRegion::termination(double max_free_edge_m) const noexcept {
  TerminationReport t;
  for (const LabelledRing& r : rings) {
    for (std::size_t i = 0; i < r.size(); ++i) {
      const double len = norm(to_m(r.next(i)) - to_m(r.path[i]));
      if (r.labels[i] == EdgeLabel::kSolid) {
        t.solid_length_m += len;
        continue;
      }
      ++t.free_edges;
      t.free_length_m += len;
      t.longest_free_edge_m = std::max(t.longest_free_edge_m, len);
      if (len > max_free_edge_m) ++t.free_edges_over;
    }
  }
  t.complete = !rings.empty() && t.free_edges_over == 0;
  return t;
}

bool SafeRegion::contains(core::Vec2 p) const {
  const ClipperLib::IntPoint q = to_mm(p);
  int winding = 0;
  for (const LabelledRing& r : rings) {
    const int in = ClipperLib::PointInPolygon(q, r.path);
    if (in == -1) return true;
    if (in == 1) winding += ClipperLib::Orientation(r.path) ? 1 : -1;
  }
  return winding > 0;
}

}  // namespace nbvscout::layout
