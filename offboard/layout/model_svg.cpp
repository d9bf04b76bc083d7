#include "offboard/layout/model_svg.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <ostream>

#include "offboard/layout/millimetres.hpp"

namespace nbvscout::layout {

namespace {

struct Box {
  double x0 = std::numeric_limits<double>::max();
  double y0 = std::numeric_limits<double>::max();
  double x1 = std::numeric_limits<double>::lowest();
  double y1 = std::numeric_limits<double>::lowest();
  void add(core::Vec2 p) {
    x0 = std::min(x0, p.x);
    y0 = std::min(y0, p.y);
    x1 = std::max(x1, p.x);
    y1 = std::max(y1, p.y);
  }
  [[nodiscard]] bool empty() const { return x1 < x0; }
};

class Coord {
 public:
  explicit Coord(core::Vec2 p) : p_(p) {}
  friend std::ostream& operator<<(std::ostream& o, const Coord& c) {
    return o << std::round(c.p_.x * 1000.0) / 1000.0 << ',' << std::round(-c.p_.y * 1000.0) / 1000.0;
  }

 private:
  core::Vec2 p_;
};

}  // namespace

void write_svg(const LayoutModel& model, std::ostream& out, double pixels_per_metre) {
  Box box;
  for (const LabelledRing& r : model.region.rings) {
    for (const ClipperLib::IntPoint& p : r.path) box.add(to_m(p));
  }
  for (const SensingPosition& s : model.path) box.add(s.pose.translation());
  if (box.empty()) box = Box{-1.0, -1.0, 1.0, 1.0};
  const double margin = 1.0;
  const double w = box.x1 - box.x0 + 2.0 * margin;
  const double h = box.y1 - box.y0 + 2.0 * margin;
  out << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
      << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << std::ceil(w * pixels_per_metre) << "\" height=\""
      << std::ceil(h * pixels_per_metre) << "\" viewBox=\"" << box.x0 - margin << ' ' << -(box.y1 + margin) << ' ' << w
      << ' ' << h << "\">\n"
      << "<title>nbvscout layout: safe region (blue), solid edges (black), free edges (red), small objects "
         "(green boxes), transient objects (orange), path and sensing positions (purple)</title>\n"
      << "<rect x=\"" << box.x0 - margin << "\" y=\"" << -(box.y1 + margin) << "\" width=\"" << w << "\" height=\"" << h
      << "\" fill=\"white\"/>\n";
  out << "<path id=\"safe-region\" fill=\"#cfe3f7\" fill-rule=\"nonzero\" stroke=\"none\" d=\"";
  for (const LabelledRing& r : model.region.rings) {
    for (std::size_t i = 0; i < r.size(); ++i) out << (i == 0 ? 'M' : 'L') << Coord(to_m(r.path[i])) << ' ';
    out << "Z ";
  }
  out << "\"/>\n";
  for (const EdgeLabel label : {EdgeLabel::kFree, EdgeLabel::kSolid}) {
    const bool solid = label == EdgeLabel::kSolid;
    out << "<g id=\"" << (solid ? "solid-edges" : "free-edges") << "\" fill=\"none\" stroke=\""
        << (solid ? "black" : "#d62728") << "\" stroke-width=\"" << (solid ? 0.05 : 0.025)
        << "\" stroke-linejoin=\"round\" stroke-linecap=\"round\">\n";
    for (const LabelledRing& r : model.region.rings) {
      const std::size_t n = r.size();
      // Runs of one label as polylines; start after a label change when there is one.
      std::size_t start = 0;
      for (std::size_t i = 0; i < n; ++i) {
        if (r.labels[i] != r.labels[(i + n - 1) % n]) {
          start = i;
          break;
        }
      }
      bool open = false;
      for (std::size_t k = 0; k < n; ++k) {
        const std::size_t i = (start + k) % n;
        if (r.labels[i] != label) {
          if (open) out << "\"/>\n";
          open = false;
          continue;
        }
        if (!open) out << "<polyline points=\"" << Coord(to_m(r.path[i]));
        open = true;
        out << ' ' << Coord(to_m(r.next(i)));
      }
      if (open) out << "\"/>\n";
    }
    out << "</g>\n";
  }
  out << "<g id=\"transient-objects\" fill=\"none\" stroke=\"#ff7f0e\" stroke-width=\"0.04\">\n";
  for (const TransientObject& t : model.transients) {
    out << "<polyline points=\"";
    for (const core::Vec2& p : t.polyline) out << Coord(p) << ' ';
    out << "\"/>\n";
  }
  out << "</g>\n<g id=\"small-objects\" fill=\"none\" stroke=\"#2ca02c\" stroke-width=\"0.03\">\n";
  for (const SmallObject& o : model.small_objects.objects()) {
    const double half = std::max(0.1, o.radius_m + 0.05);
    out << "<rect x=\"" << o.centre.x - half << "\" y=\"" << -(o.centre.y + half) << "\" width=\"" << 2.0 * half
        << "\" height=\"" << 2.0 * half << "\"/>\n";
  }
  out << "</g>\n<g id=\"path\" stroke=\"#7b3294\">\n<polyline fill=\"none\" stroke-width=\"0.03\" points=\"";
  for (const SensingPosition& s : model.path) out << Coord(s.pose.translation()) << ' ';
  out << "\"/>\n";
  for (const SensingPosition& s : model.path) {
    out << "<circle cx=\"" << s.pose.x << "\" cy=\"" << -s.pose.y << "\" r=\"0.06\" stroke-width=\"0.02\" fill=\""
        << (s.merged ? "#7b3294" : "none") << "\"/>\n";
  }
  out << "</g>\n</svg>\n";
}

}  // namespace nbvscout::layout
