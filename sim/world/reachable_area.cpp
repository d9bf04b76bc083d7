#include "sim/world/reachable_area.hpp"

#include <algorithm>
#include <cmath>

#include "sim/world/clipper_units.hpp"

namespace nbvscout::world {

namespace {

constexpr double kArcToleranceMm = 0.25;

ClipperLib::Paths offset(const ClipperLib::Paths& paths, double delta_m) {
  ClipperLib::ClipperOffset co(2.0, kArcToleranceMm);
  co.AddPaths(paths, ClipperLib::jtRound, ClipperLib::etClosedPolygon);
  ClipperLib::Paths out;
  co.Execute(out, delta_m * kClipperUnitsPerMetre);
  return out;
}

// The outer boundary with its holes of each connected component.
std::vector<ClipperLib::Paths> components(const ClipperLib::Paths& paths) {
  ClipperLib::Clipper c;
  c.AddPaths(paths, ClipperLib::ptSubject, true);
  ClipperLib::PolyTree tree;
  c.Execute(ClipperLib::ctUnion, tree, ClipperLib::pftNonZero, ClipperLib::pftNonZero);
  std::vector<ClipperLib::Paths> out;
  for (ClipperLib::PolyNode* n = tree.GetFirst(); n != nullptr; n = n->GetNext()) {
    if (n->IsHole()) continue;
    ClipperLib::Paths comp{n->Contour};
    for (const ClipperLib::PolyNode* h : n->Childs) comp.push_back(h->Contour);
    out.push_back(std::move(comp));
  }
  return out;
}

bool inside(const ClipperLib::Paths& component, const ClipperLib::IntPoint& p) {
  if (component.empty() || ClipperLib::PointInPolygon(p, component.front()) == 0) return false;
  for (std::size_t i = 1; i < component.size(); ++i) {
    if (ClipperLib::PointInPolygon(p, component[i]) == 1) return false;
  }
  return true;
}

ClipperLib::IntPoint to_point(core::Vec2 p) { return {to_clipper_units(p.x), to_clipper_units(p.y)}; }

}  // namespace

std::optional<ReachableArea> ReachableArea::compute(const FloorPlan& plan, core::Vec2 start, double robot_radius_m,
                                                    std::string& error) {
  if (!(robot_radius_m >= 0.0) || !std::isfinite(start.x) || !std::isfinite(start.y)) {
    error = "reachable area: the start must be finite and the robot radius >= 0 metres";
    return std::nullopt;
  }
  const ClipperLib::IntPoint s = to_point(start);
  const ClipperLib::Paths eroded = robot_radius_m > 0.0 ? offset(plan.free_region(), -robot_radius_m) : plan.free_region();
  const auto comps = components(eroded);
  const auto it = std::find_if(comps.begin(), comps.end(), [&](const ClipperLib::Paths& c) { return inside(c, s); });
  if (it == comps.end()) {
    error = "reachable area: a disc of radius " + std::to_string(robot_radius_m) + " m does not fit at (" +
            std::to_string(start.x) + ", " + std::to_string(start.y) + ") in " + plan.name();
    return std::nullopt;
  }
  ReachableArea area;
  if (robot_radius_m > 0.0) {
    ClipperLib::Clipper c;
    c.AddPaths(offset(*it, robot_radius_m), ClipperLib::ptSubject, true);
    c.AddPaths(plan.free_region(), ClipperLib::ptClip, true);
    c.Execute(ClipperLib::ctIntersection, area.region_, ClipperLib::pftNonZero, ClipperLib::pftNonZero);
  } else {
    area.region_ = *it;
  }
  area.area_m2_ = world::area_m2(area.region_);
  return area;
}

std::vector<Ring> ReachableArea::rings() const {
  std::vector<Ring> out;
  out.reserve(region_.size());
  for (const ClipperLib::Path& p : region_) out.push_back(from_clipper(p));
  return out;
}

bool ReachableArea::contains(core::Vec2 p) const noexcept {
  const ClipperLib::IntPoint q = to_point(p);
  int winding = 0;
  for (const ClipperLib::Path& path : region_) {
    const int r = ClipperLib::PointInPolygon(q, path);
    if (r < 0) return false;
    if (r == 1) winding += ClipperLib::Orientation(path) ? 1 : -1;
  }
  return winding > 0;
}

double ReachableArea::area_inside_m2(std::span<const Ring> polygons, PolygonFill fill) const {
  ClipperLib::Clipper c;
  c.AddPaths(region_, ClipperLib::ptSubject, true);
  c.AddPaths(to_clipper(polygons), ClipperLib::ptClip, true);
  ClipperLib::Paths out;
  c.Execute(ClipperLib::ctIntersection, out, ClipperLib::pftNonZero,
            fill == PolygonFill::kEvenOdd ? ClipperLib::pftEvenOdd : ClipperLib::pftNonZero);
  return world::area_m2(out);
}

double ReachableArea::fraction_inside(std::span<const Ring> polygons, PolygonFill fill) const {
  if (!(area_m2_ > 0.0)) return 0.0;
  return std::clamp(area_inside_m2(polygons, fill) / area_m2_, 0.0, 1.0);
}

std::optional<core::Vec2> suggest_start(const FloorPlan& plan, double robot_radius_m, double max_clearance_m) {
  // An eroded component that reached the box lies the radius away from it.
  const double margin = robot_radius_m + 0.005;
  const ClipperLib::cInt lo_x = to_clipper_units(plan.min_corner().x + margin);
  const ClipperLib::cInt lo_y = to_clipper_units(plan.min_corner().y + margin);
  const ClipperLib::cInt hi_x = to_clipper_units(plan.max_corner().x - margin);
  const ClipperLib::cInt hi_y = to_clipper_units(plan.max_corner().y - margin);
  const auto touches_box = [&](const ClipperLib::Paths& comp) {
    for (const ClipperLib::IntPoint& p : comp.front()) {
      if (p.X <= lo_x || p.Y <= lo_y || p.X >= hi_x || p.Y >= hi_y) return true;
    }
    return false;
  };
  // The chosen component, from the free space eroded by the robot radius.
  auto comps = components(offset(plan.free_region(), -robot_radius_m));
  if (comps.empty()) return std::nullopt;
  const auto area = [](const ClipperLib::Paths& c) { return area_m2(c); };
  const auto pick = [&](const std::vector<ClipperLib::Paths>& cs) {
    const ClipperLib::Paths* best = nullptr;
    for (const auto& c : cs) {
      if (!touches_box(c) && (best == nullptr || area(c) > area(*best))) best = &c;
    }
    if (best == nullptr) {
      for (const auto& c : cs) {
        if (best == nullptr || area(c) > area(*best)) best = &c;
      }
    }
    return *best;
  };
  const ClipperLib::Paths chosen = pick(comps);
  // Deepest point: bisection on how far the chosen component can be eroded.
  double lo = 0.0;
  double hi = 0.5 * std::max(plan.max_corner().x - plan.min_corner().x, plan.max_corner().y - plan.min_corner().y);
  ClipperLib::Paths deepest = chosen;
  while (hi - lo > 0.01) {
    const double mid = 0.5 * (lo + hi);
    const ClipperLib::Paths e = offset(chosen, -mid);
    if (e.empty()) {
      hi = mid;
    } else {
      lo = mid;
      deepest = e;
    }
  }
  // Deeper than the sensor can see: the chosen component (already the
  // radius from the walls) eroded to max_clearance_m from the walls instead,
  // whose vertices lie that far from the nearest wall.
  const double cap = std::max(0.0, max_clearance_m - robot_radius_m);
  const bool capped = lo > cap;
  if (capped) deepest = offset(chosen, -cap);
  const auto deep = components(deepest);
  const ClipperLib::Paths* best = &deep.front();
  for (const auto& c : deep) {
    if (area(c) > area(*best)) best = &c;
  }
  if (capped) {
    return core::Vec2{static_cast<double>(best->front().front().X) / kClipperUnitsPerMetre,
                static_cast<double>(best->front().front().Y) / kClipperUnitsPerMetre};
  }
  // The vertex mean of the last non-empty erosion, or its first vertex if
  // that mean falls outside it.
  double sx = 0.0;
  double sy = 0.0;
  for (const ClipperLib::IntPoint& p : best->front()) {
    sx += static_cast<double>(p.X);
    sy += static_cast<double>(p.Y);
  }
  const double n = static_cast<double>(best->front().size());
  core::Vec2 centre{sx / n / kClipperUnitsPerMetre, sy / n / kClipperUnitsPerMetre};
  if (!inside(*best, to_point(centre))) {
    centre = {static_cast<double>(best->front().front().X) / kClipperUnitsPerMetre,
              static_cast<double>(best->front().front().Y) / kClipperUnitsPerMetre};
  }
  return centre;
}

}  // namespace nbvscout::world
