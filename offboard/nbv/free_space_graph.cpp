#include "offboard/nbv/free_space_graph.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <queue>
#include <utility>

#include "offboard/layout/millimetres.hpp"
#include "onboard/fit/segment_distance.hpp"

namespace nbvscout::nbv {

using core::Vec2;

namespace {

// -1 on the boundary, else the even-odd fill of `paths` at p (0 or 1).
int classify(const ClipperLib::Paths& paths, core::Vec2 p) {
  const ClipperLib::IntPoint ip = layout::to_mm(p);
  int inside = 0;
  for (const ClipperLib::Path& path : paths) {
    const int r = ClipperLib::PointInPolygon(ip, path);
    if (r < 0) return -1;
    inside ^= r;
  }
  return inside;
}

double orient(core::Vec2 a, core::Vec2 b, core::Vec2 c) { return core::cross(b - a, c - a); }

// The point of edge i of closed path `path` (mm) nearest p, in metres.
core::Vec2 nearest_on_edge(const ClipperLib::Path& path, std::size_t i, core::Vec2 p) {
  const core::Vec2 a = layout::to_m(path[i]);
  const core::Vec2 e = layout::to_m(path[i + 1 == path.size() ? 0 : i + 1]) - a;
  const double len2 = core::dot(e, e);
  const double t = len2 > 0.0 ? std::clamp(core::dot(p - a, e) / len2, 0.0, 1.0) : 0.0;
  return a + t * e;
}

bool on_segment(core::Vec2 a, core::Vec2 b, core::Vec2 p) {
  return std::min(a.x, b.x) <= p.x && p.x <= std::max(a.x, b.x) && std::min(a.y, b.y) <= p.y &&
         p.y <= std::max(a.y, b.y);
}

// Closed segments [a, b] and [c, d] share a point.
bool intersects(core::Vec2 a, core::Vec2 b, core::Vec2 c, core::Vec2 d) {
  const double d1 = orient(c, d, a);
  const double d2 = orient(c, d, b);
  const double d3 = orient(a, b, c);
  const double d4 = orient(a, b, d);
  if (((d1 > 0 && d2 < 0) || (d1 < 0 && d2 > 0)) && ((d3 > 0 && d4 < 0) || (d3 < 0 && d4 > 0))) return true;
  return (d1 == 0 && on_segment(c, d, a)) || (d2 == 0 && on_segment(c, d, b)) || (d3 == 0 && on_segment(a, b, c)) ||
         (d4 == 0 && on_segment(a, b, d));
}

// Every chain of consecutive solid edges of F, as open paths (mm).
ClipperLib::Paths solid_chains(const layout::SafeRegion& region) {
  ClipperLib::Paths out;
  for (const layout::LabelledRing& ring : region.rings) {
    const std::size_t n = ring.size();
    std::size_t first = 0;
    while (first < n && ring.labels[first] == layout::EdgeLabel::kSolid) ++first;
    ClipperLib::Path cur;
    for (std::size_t k = 0; k < n; ++k) {
      const std::size_t i = first == n ? k : (first + k) % n;
      if (ring.labels[i] == layout::EdgeLabel::kSolid) {
        if (cur.empty()) cur.push_back(ring.path[i]);
        cur.push_back(ring.next(i));
      } else if (!cur.empty()) {
        out.push_back(std::move(cur));
        cur.clear();
      }
    }
    if (!cur.empty()) out.push_back(std::move(cur));
  }
  return out;
}

// The parts of `chains` (solid edges of F) lying inside F eroded by 1 cm:
// where overlapping rings let F leak through a seen wall. Shrinking F keeps
// off every other solid edge already, as it lies on F's boundary.
ClipperLib::Paths leaks(const layout::SafeRegion& region, const ClipperLib::Paths& chains) {
  ClipperLib::Clipper clip;
  clip.AddPaths(chains, ClipperLib::ptSubject, false);
  clip.AddPaths(region.shrunk(0.01), ClipperLib::ptClip, true);
  ClipperLib::PolyTree tree;
  clip.Execute(ClipperLib::ctIntersection, tree, ClipperLib::pftNonZero, ClipperLib::pftNonZero);
  ClipperLib::Paths out;
  ClipperLib::OpenPathsFromPolyTree(tree, out);
  return out;
}

// `free` minus the disc-swept band of `radius_m` around every solid chain.
ClipperLib::Paths keep_off(const ClipperLib::Paths& free, const ClipperLib::Paths& chains, double radius_m) {
  ClipperLib::ClipperOffset offset;
  offset.ArcTolerance = 10.0;  // mm
  offset.AddPaths(chains, ClipperLib::jtRound, ClipperLib::etOpenRound);
  ClipperLib::Paths band;
  offset.Execute(band, static_cast<double>(layout::to_mm(radius_m)));
  ClipperLib::Clipper clip;
  clip.AddPaths(free, ClipperLib::ptSubject, true);
  clip.AddPaths(band, ClipperLib::ptClip, true);
  ClipperLib::Paths out;
  clip.Execute(ClipperLib::ctDifference, out, ClipperLib::pftNonZero, ClipperLib::pftNonZero);
  return out;
}

}  // namespace

void FreeSpaceGraph::build(const layout::SafeRegion& region, core::Vec2 start,
                           std::span<const layout::ModelSegment> walls, std::span<const core::Vec2> anchors) {
  start_ = start;
  ClipperLib::Paths chains = solid_chains(region);
  if (!walls.empty()) {
    // Only the polylines that stand off F's boundary and inside F can leak:
    // most lie on the boundary (they bound their own view's f) or beyond it.
    ea_.clear();
    eb_.clear();
    for (const layout::LabelledRing& ring : region.rings) {
      for (std::size_t i = 0; i < ring.size(); ++i) {
        ea_.push_back(layout::to_m(ring.path[i]));
        eb_.push_back(layout::to_m(ring.next(i)));
      }
    }
    edge_grid_.build(ea_, eb_);
    constexpr double kOnBoundaryM = 0.02;
    const Vec2 pad{kOnBoundaryM, kOnBoundaryM};
    const auto on_boundary = [&](Vec2 p) {
      bool near = false;
      edge_grid_.query(p - pad, p + pad, [&](std::size_t i) {
        if (fit::squared_distance_to_segment(p.x, p.y, ea_[i].x, ea_[i].y, eb_[i].x, eb_[i].y) <=
            kOnBoundaryM * kOnBoundaryM) {
          near = true;
        }
      });
      return near;
    };
    for (const layout::ModelSegment& w : walls) {
      bool leaks_here = false;
      for (const double f : {0.25, 0.5, 0.75}) {
        const Vec2 p = w.a + f * (w.b - w.a);
        if (!on_boundary(p) && region.contains(p)) {
          leaks_here = true;
          break;
        }
      }
      if (leaks_here) chains.push_back({layout::to_mm(w.a), layout::to_mm(w.b)});
    }
  }
  const ClipperLib::Paths leaked = leaks(region, chains);
  const double walls_m = params_.robot_radius_m + 0.5 * params_.clearance_m;
  const double nodes_m = params_.robot_radius_m + params_.clearance_m;
  walls_region_ = leaked.empty() ? region.shrunk(walls_m) : keep_off(region.shrunk(walls_m), leaked, walls_m);
  // Eroding by a then by b is eroding by a + b: the nodes' region is the walls' region shrunk by the rest.
  nodes_region_.clear();
  {
    ClipperLib::ClipperOffset offset(2.0);
    offset.AddPaths(walls_region_, ClipperLib::jtMiter, ClipperLib::etClosedPolygon);
    offset.Execute(nodes_region_, -static_cast<double>(layout::to_mm(nodes_m - walls_m)));
  }
  ClipperLib::CleanPolygons(nodes_region_, static_cast<double>(layout::to_mm(params_.simplify_m)));
  std::erase_if(nodes_region_, [](const ClipperLib::Path& p) { return p.size() < 3; });
  wa_.clear();
  wb_.clear();
  for (const ClipperLib::Path& p : walls_region_) {
    for (std::size_t i = 0; i < p.size(); ++i) {
      wa_.push_back(layout::to_m(p[i]));
      wb_.push_back(layout::to_m(p[i + 1 == p.size() ? 0 : i + 1]));
    }
  }
  grid_.build(wa_, wb_);
  sa_.clear();
  sb_.clear();
  for (const ClipperLib::Path& chain : chains) {
    for (std::size_t i = 0; i + 1 < chain.size(); ++i) {
      sa_.push_back(layout::to_m(chain[i]));
      sb_.push_back(layout::to_m(chain[i + 1]));
    }
  }
  solid_grid_.build(sa_, sb_);
  core::Vec2 graph_start = start;
  snap_m_ = 0.0;
  bool start_ok = true;
  if (!goal_region_interior(start)) {
    if (const std::optional<core::Vec2> g = clear_snap(start)) {
      graph_start = *g;
      snap_m_ = core::norm(*g - start);
    } else if (!safe(start)) {
      start_ok = false;
    }
  }
  start_usable_ = start_ok;
  nodes_.assign(1, graph_start);
  tangent_u_.assign(1, graph_start);
  tangent_w_.assign(1, graph_start);
  lo_ = {1e300, 1e300};
  hi_ = {-1e300, -1e300};
  for (const ClipperLib::Path& p : nodes_region_) {
    const std::size_t n = p.size();
    for (std::size_t i = 0; i < n; ++i) {
      const core::Vec2 u = layout::to_m(p[(i + n - 1) % n]);
      const core::Vec2 v = layout::to_m(p[i]);
      const core::Vec2 w = layout::to_m(p[(i + 1) % n]);
      lo_ = {std::min(lo_.x, v.x), std::min(lo_.y, v.y)};
      hi_ = {std::max(hi_.x, v.x), std::max(hi_.y, v.y)};
      // Free space on the left (outer rings counter-clockwise, holes clockwise): a right turn is reflex.
      if (core::cross(v - u, w - v) < 0.0) {
        nodes_.push_back(v);
        tangent_u_.push_back(u);
        tangent_w_.push_back(w);
      }
    }
  }
  // Anchors: a place the robot stood within reach of two or more outer
  // rings of the goal region (a doorway the region is pinched shut in) is a node,
  // and so is the nearest point of each such ring that it reaches by a move
  // crossing no solid edge of F, through F. A node's own neighbours stand
  // in for its tangent test: with both set to the node, every line is a
  // tangent there, as from the start.
  anchor_links_.clear();
  const double reach_m = 2.0 * (params_.robot_radius_m + params_.clearance_m);
  constexpr double kSamePlaceM = 0.05;
  std::vector<core::Vec2> placed;
  std::vector<core::Vec2> snaps;
  std::vector<std::pair<std::size_t, core::Vec2>> nearest;  // (outer ring, its nearest point) within reach
  if (!anchors.empty()) {
    ga_.clear();
    gb_.clear();
    gring_.clear();
    gvertex_.clear();
    for (std::size_t r = 0; r < nodes_region_.size(); ++r) {
      const ClipperLib::Path& path = nodes_region_[r];
      if (!ClipperLib::Orientation(path)) continue;  // a hole: the same part of the region as its outer ring
      for (std::size_t i = 0; i < path.size(); ++i) {
        ga_.push_back(layout::to_m(path[i]));
        gb_.push_back(layout::to_m(path[i + 1 == path.size() ? 0 : i + 1]));
        gring_.push_back(r);
        gvertex_.push_back(i);
      }
    }
    goal_grid_.build(ga_, gb_);
  }
  const core::Vec2 pad{reach_m, reach_m};
  for (const core::Vec2 a : anchors) {
    nearest.clear();
    goal_grid_.query(a - pad, a + pad, [&](std::size_t i) {
      const core::Vec2 c = nearest_on_edge(nodes_region_[gring_[i]], gvertex_[i], a);
      const double d = core::norm(c - a);
      if (d > reach_m) return;
      const auto it = std::find_if(nearest.begin(), nearest.end(), [&](const auto& n) { return n.first == gring_[i]; });
      if (it == nearest.end()) {
        nearest.emplace_back(gring_[i], c);
      } else if (d < core::norm(it->second - a)) {
        it->second = c;
      }
    });
    if (nearest.size() < 2 || !region.contains(a)) continue;
    if (std::any_of(placed.begin(), placed.end(), [&](core::Vec2 b) { return core::norm(a - b) < kSamePlaceM; })) continue;
    placed.push_back(a);
    snaps.clear();
    for (const auto& [ring, c] : nearest) {
      if (region.contains(0.5 * (a + c)) && crosses_no_solid_edge(a, c)) snaps.push_back(c);
    }
    if (snaps.size() < 2) continue;
    const std::size_t anchor = nodes_.size();
    nodes_.push_back(a);
    tangent_u_.push_back(a);
    tangent_w_.push_back(a);
    for (const core::Vec2 c : snaps) {
      anchor_links_.emplace_back(anchor, nodes_.size());
      nodes_.push_back(c);
      tangent_u_.push_back(c);
      tangent_w_.push_back(c);
    }
  }
  const std::size_t n = nodes_.size();
  std::vector<std::vector<std::pair<std::size_t, double>>> adj(n);
  const bool start_safe = start_ok && safe(graph_start);
  // A shortest path bends at a reflex vertex only along a line that keeps both of its neighbours on
  // one side (a tangent); other pairs are never tested for visibility. Not from the start: on the
  // goal region's boundary (snapped there), or left inside the band, the lines to the nearest
  // vertices run along or into the region's edges, not tangent to them, to rounding; every node
  // it sees is its neighbour.
  const auto tangent = [&](std::size_t i, core::Vec2 x) {
    const double s1 = core::cross(x - nodes_[i], tangent_u_[i] - nodes_[i]);
    const double s2 = core::cross(x - nodes_[i], tangent_w_[i] - nodes_[i]);
    return s1 * s2 >= 0.0;
  };
  for (std::size_t i = 0; i < n; ++i) {
    if (i == 0 && !start_safe) continue;
    for (std::size_t j = i + 1; j < n; ++j) {
      if (i != 0 && (!tangent(i, nodes_[j]) || !tangent(j, nodes_[i]))) continue;
      if (!visible(nodes_[i], nodes_[j])) continue;
      const double len = core::norm(nodes_[j] - nodes_[i]);
      adj[i].emplace_back(j, len);
      adj[j].emplace_back(i, len);
    }
  }
  for (const auto& [anchor, snap] : anchor_links_) {
    const double len = core::norm(nodes_[snap] - nodes_[anchor]);
    adj[anchor].emplace_back(snap, len);
    adj[snap].emplace_back(anchor, len);
  }
  dist_.assign(n, kUnreachable);
  parent_.assign(n, n);
  using Item = std::pair<double, std::size_t>;
  std::priority_queue<Item, std::vector<Item>, std::greater<>> open;
  if (!start_ok) return;  // no move out of the walls' band clears F's walls: nothing is reachable
  dist_[0] = snap_m_;
  open.emplace(snap_m_, 0);
  while (!open.empty()) {
    const auto [d, u] = open.top();
    open.pop();
    if (d > dist_[u]) continue;
    for (const auto& [v, len] : adj[u]) {
      if (d + len < dist_[v]) {
        dist_[v] = d + len;
        parent_[v] = u;
        open.emplace(dist_[v], v);
      }
    }
  }
}

bool FreeSpaceGraph::safe(core::Vec2 q) const { return classify(walls_region_, q) == 1; }

bool FreeSpaceGraph::goal_region_contains(core::Vec2 q) const { return classify(nodes_region_, q) != 0; }

bool FreeSpaceGraph::goal_region_interior(core::Vec2 q) const { return classify(nodes_region_, q) == 1; }

bool FreeSpaceGraph::visible(core::Vec2 a, core::Vec2 b) {
  bool blocked = false;
  grid_.walk(
      a, b, [&](std::size_t i) { blocked = blocked || intersects(a, b, wa_[i], wb_[i]); },
      [&](double) { return blocked; });
  return !blocked;
}

bool FreeSpaceGraph::crosses_no_solid_edge(core::Vec2 a, core::Vec2 b) {
  bool blocked = false;
  solid_grid_.walk(
      a, b, [&](std::size_t i) { blocked = blocked || intersects(a, b, sa_[i], sb_[i]); },
      [&](double) { return blocked; });
  return !blocked;
}

std::optional<core::Vec2> FreeSpaceGraph::clear_snap(core::Vec2 p) {
  std::vector<std::pair<double, core::Vec2>> points;
  for (const ClipperLib::Path& path : nodes_region_) {
    for (std::size_t i = 0; i < path.size(); ++i) {
      const core::Vec2 c = nearest_on_edge(path, i, p);
      points.emplace_back(core::norm(p - c), c);
    }
  }
  std::sort(points.begin(), points.end(), [](const auto& x, const auto& y) { return x.first < y.first; });
  for (const auto& [d, c] : points) {
    if (crosses_no_solid_edge(p, c)) return c;
  }
  return std::nullopt;
}

std::optional<core::Vec2> FreeSpaceGraph::sample(std::mt19937_64& rng, std::size_t tries) const {
  if (nodes_region_.empty()) return std::nullopt;
  std::uniform_real_distribution<double> ux(lo_.x, hi_.x);
  std::uniform_real_distribution<double> uy(lo_.y, hi_.y);
  for (std::size_t k = 0; k < tries; ++k) {
    const core::Vec2 q{ux(rng), uy(rng)};
    if (classify(nodes_region_, q) == 1) return q;
  }
  return std::nullopt;
}

std::size_t FreeSpaceGraph::best_parent(core::Vec2 q, double& length) {
  length = kUnreachable;
  order_.clear();
  for (std::size_t i = 0; i < nodes_.size(); ++i) {
    if (dist_[i] != kUnreachable) order_.emplace_back(dist_[i] + core::norm(q - nodes_[i]), i);
  }
  // dist(v) + |v q| is the path's length through v: the first v (by it) that sees q is the best.
  std::sort(order_.begin(), order_.end());
  for (const auto& [l, i] : order_) {
    if (visible(nodes_[i], q)) {
      length = l;
      return i;
    }
  }
  return nodes_.size();
}

double FreeSpaceGraph::distance_to(core::Vec2 q) {
  if (nodes_.empty()) return kUnreachable;
  double length = kUnreachable;
  static_cast<void>(best_parent(q, length));
  return length;
}

std::vector<core::Vec2> FreeSpaceGraph::path_to(core::Vec2 q) {
  std::vector<core::Vec2> out;
  if (nodes_.empty()) return out;
  double length = kUnreachable;
  std::size_t v = best_parent(q, length);
  if (v == nodes_.size()) return out;
  out.push_back(q);
  while (v < nodes_.size()) {
    out.push_back(nodes_[v]);
    v = parent_[v];
  }
  if (snap_m_ > 0.0) out.push_back(start_);
  std::reverse(out.begin(), out.end());
  return out;
}

std::optional<core::Vec2> FreeSpaceGraph::nearest_goal(core::Vec2 p) const {
  std::optional<core::Vec2> best;
  double best_d = kUnreachable;
  for (const ClipperLib::Path& path : nodes_region_) {
    for (std::size_t i = 0; i < path.size(); ++i) {
      const core::Vec2 c = nearest_on_edge(path, i, p);
      const double d = core::norm(p - c);
      if (d < best_d) {
        best_d = d;
        best = c;
      }
    }
  }
  return best;
}

}  // namespace nbvscout::nbv
