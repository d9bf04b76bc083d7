#include "offboard/layout/transient_detector.hpp"

#include <algorithm>
#include <limits>

#include "offboard/layout/millimetres.hpp"

namespace nbvscout::layout {

void TransientDetector::detect(const SafeRegion& region, const LabelledRing& f, std::uint32_t step,
                               std::vector<TransientObject>& out) const {
  if (f.size() < 3 || region.empty()) return;
  ClipperLib::cInt x0 = std::numeric_limits<ClipperLib::cInt>::max();
  ClipperLib::cInt y0 = x0;
  ClipperLib::cInt x1 = std::numeric_limits<ClipperLib::cInt>::min();
  ClipperLib::cInt y1 = x1;
  for (const ClipperLib::IntPoint& p : f.path) {
    x0 = std::min(x0, p.X);
    y0 = std::min(y0, p.Y);
    x1 = std::max(x1, p.X);
    y1 = std::max(y1, p.Y);
  }
  // Solid runs of F whose edges touch f's box, as open paths.
  ClipperLib::Paths lines;
  for (const LabelledRing& r : region.rings) {
    const std::size_t n = r.size();
    ClipperLib::Path run;
    for (std::size_t i = 0; i < n; ++i) {
      const ClipperLib::IntPoint& a = r.path[i];
      const ClipperLib::IntPoint& b = r.next(i);
      const bool near = std::max(a.X, b.X) >= x0 && std::min(a.X, b.X) <= x1 && std::max(a.Y, b.Y) >= y0 &&
                        std::min(a.Y, b.Y) <= y1;
      if (r.labels[i] == EdgeLabel::kSolid && near) {
        if (run.empty()) run.push_back(a);
        run.push_back(b);
        continue;
      }
      if (run.size() >= 2) lines.push_back(run);
      run.clear();
    }
    if (run.size() >= 2) lines.push_back(run);
  }
  if (lines.empty()) return;
  ClipperLib::ClipperOffset offset;
  offset.AddPath(f.path, ClipperLib::jtMiter, ClipperLib::etClosedPolygon);
  ClipperLib::Paths inner;
  offset.Execute(inner, -params_.transient_margin_m * kMillimetresPerMetre);
  if (inner.empty()) return;
  ClipperLib::Clipper clipper;
  (void)clipper.AddPaths(lines, ClipperLib::ptSubject, false);
  (void)clipper.AddPaths(inner, ClipperLib::ptClip, true);
  ClipperLib::PolyTree tree;
  if (!clipper.Execute(ClipperLib::ctIntersection, tree, ClipperLib::pftNonZero, ClipperLib::pftNonZero)) return;
  ClipperLib::Paths pieces;
  ClipperLib::OpenPathsFromPolyTree(tree, pieces);
  for (const ClipperLib::Path& p : pieces) {
    double len = 0.0;
    for (std::size_t i = 1; i < p.size(); ++i) len += norm(to_m(p[i]) - to_m(p[i - 1]));
    if (len < params_.transient_min_length_m) continue;
    TransientObject t;
    t.step = step;
    for (const ClipperLib::IntPoint& q : p) t.polyline.push_back(to_m(q));
    out.push_back(std::move(t));
  }
}

}  // namespace nbvscout::layout
