#include "offboard/layout/region_merger.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "offboard/layout/millimetres.hpp"

namespace nbvscout::layout {

namespace {

constexpr std::uint32_t kNone = std::numeric_limits<std::uint32_t>::max();

std::uint64_t mix(std::uint64_t x) {
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

std::uint64_t edge_key(const ClipperLib::IntPoint& a, const ClipperLib::IntPoint& b) {
  std::uint64_t h = mix(static_cast<std::uint64_t>(a.X));
  h = mix(h ^ static_cast<std::uint64_t>(a.Y));
  h = mix(h ^ static_cast<std::uint64_t>(b.X));
  return mix(h ^ static_cast<std::uint64_t>(b.Y));
}

struct Bounds {
  ClipperLib::cInt x0 = std::numeric_limits<ClipperLib::cInt>::max();
  ClipperLib::cInt y0 = std::numeric_limits<ClipperLib::cInt>::max();
  ClipperLib::cInt x1 = std::numeric_limits<ClipperLib::cInt>::min();
  ClipperLib::cInt y1 = std::numeric_limits<ClipperLib::cInt>::min();
  void add(const ClipperLib::IntPoint& p) {
    x0 = std::min(x0, p.X);
    y0 = std::min(y0, p.Y);
    x1 = std::max(x1, p.X);
    y1 = std::max(y1, p.Y);
  }
  [[nodiscard]] bool meets(const ClipperLib::IntPoint& a, const ClipperLib::IntPoint& b, ClipperLib::cInt pad) const {
    return std::max(a.X, b.X) >= x0 - pad && std::min(a.X, b.X) <= x1 + pad && std::max(a.Y, b.Y) >= y0 - pad &&
           std::min(a.Y, b.Y) <= y1 + pad;
  }
};

}  // namespace

RegionMerger::RegionMerger(const MergeParams& params)
    : params_(params), fuser_(params.solid_fuse_tolerance_m, params.free_fuse_tolerance_m), near_grid_(0.5) {}

void RegionMerger::index_inputs(const SafeRegion& region, const LabelledRing& f) {
  edges_.clear();
  chain_.clear();
  exact_.clear();
  near_.clear();
  near_a_.clear();
  near_b_.clear();
  Bounds fb;
  for (const ClipperLib::IntPoint& p : f.path) fb.add(p);
  f_x0_ = fb.x0;
  f_y0_ = fb.y0;
  f_x1_ = fb.x1;
  f_y1_ = fb.y1;
  const auto pad = static_cast<ClipperLib::cInt>(kLabelToleranceMm) + 1;
  std::size_t total = f.size();
  for (const LabelledRing& r : region.rings) total += r.size();
  exact_.reserve(total);
  const auto add_ring = [&](const LabelledRing& r) {
    for (std::size_t i = 0; i < r.size(); ++i) {
      const auto idx = static_cast<std::uint32_t>(edges_.size());
      edges_.push_back(Edge{r.path[i], r.next(i), r.labels[i]});
      const auto [it, inserted] = exact_.try_emplace(edge_key(r.path[i], r.next(i)), idx);
      chain_.push_back(inserted ? kNone : it->second);
      it->second = idx;
      if (fb.meets(r.path[i], r.next(i), pad)) {
        near_.push_back(idx);
        near_a_.push_back(to_m(r.path[i]));
        near_b_.push_back(to_m(r.next(i)));
      }
    }
  };
  for (const LabelledRing& r : region.rings) add_ring(r);
  add_ring(f);
  near_grid_.build(near_a_, near_b_);
}

void RegionMerger::label_edge(const ClipperLib::IntPoint& a, const ClipperLib::IntPoint& b, MergeStats& stats) {
  pieces_.clear();
  const auto it = exact_.find(edge_key(a, b));
  bool found = false;
  if (it != exact_.end()) {
    bool solid = false;
    for (std::uint32_t i = it->second; i != kNone; i = chain_[i]) {
      if (edges_[i].a == a && edges_[i].b == b) {
        found = true;
        solid = solid || edges_[i].label == EdgeLabel::kSolid;
      }
    }
    // A free input edge may coincide with (part of) a solid one of the other
    // input, where both boundaries run; only near f can that happen.
    if (found && (solid || !near_f(a, b))) {
      pieces_.emplace_back(a, solid ? EdgeLabel::kSolid : EdgeLabel::kFree);
      return;
    }
  }
  if (!found) ++stats.split_edges;
  const core::Vec2 pa = to_m(a);
  const core::Vec2 pb = to_m(b);
  const double len = norm(pb - pa);
  const double covered = coverage(pa, pb);
  if (!found && covered < 0.5 * len) ++stats.unlabelled_edges;
  // Solid spans along a-b, gaps under kMinPieceMm bridged, spans under it dropped.
  constexpr double kMinPiece = kMinPieceMm / kMillimetresPerMetre;
  std::size_t w = 0;
  for (std::size_t i = 0; i < spans_.size(); ++i) {
    if (w > 0 && spans_[i].first - spans_[w - 1].second < kMinPiece) {
      spans_[w - 1].second = std::max(spans_[w - 1].second, spans_[i].second);
    } else {
      spans_[w++] = spans_[i];
    }
  }
  spans_.resize(w);
  double solid = 0.0;
  for (const auto& [s0, s1] : spans_) solid += s1 - s0;
  if (len < 2.0 * kMinPiece || spans_.empty()) {  // one piece, the majority label
    pieces_.emplace_back(a, solid >= 0.5 * len ? EdgeLabel::kSolid : EdgeLabel::kFree);
    return;
  }
  const core::Vec2 u = (1.0 / len) * (pb - pa);
  const auto push = [&](double at, EdgeLabel label) {
    if (!pieces_.empty() && pieces_.back().second == label) return;
    pieces_.emplace_back(pieces_.empty() ? a : to_mm(pa + at * u), label);
  };
  double pos = 0.0;
  for (const auto& [s0, s1] : spans_) {
    if (s1 - s0 < kMinPiece) continue;
    if (s0 - pos >= kMinPiece) push(pos, EdgeLabel::kFree);
    push(s0, EdgeLabel::kSolid);
    pos = s1;
  }
  if (pieces_.empty() || len - pos >= kMinPiece) push(pos, EdgeLabel::kFree);
}

bool RegionMerger::near_f(const ClipperLib::IntPoint& a, const ClipperLib::IntPoint& b) const {
  const auto pad = static_cast<ClipperLib::cInt>(kLabelToleranceMm) + 1;
  return std::max(a.X, b.X) >= f_x0_ - pad && std::min(a.X, b.X) <= f_x1_ + pad && std::max(a.Y, b.Y) >= f_y0_ - pad &&
         std::min(a.Y, b.Y) <= f_y1_ + pad;
}

double RegionMerger::coverage(core::Vec2 pa, core::Vec2 pb) {
  spans_.clear();
  const core::Vec2 d = pb - pa;
  const double len = norm(d);
  if (len <= 0.0) return 0.0;
  const core::Vec2 u = (1.0 / len) * d;
  const double tol = kLabelToleranceMm / kMillimetresPerMetre;
  double total = 0.0;
  const core::Vec2 lo{std::min(pa.x, pb.x) - tol, std::min(pa.y, pb.y) - tol};
  const core::Vec2 hi{std::max(pa.x, pb.x) + tol, std::max(pa.y, pb.y) + tol};
  near_grid_.query(lo, hi, [&](std::size_t k) {
    const Edge& e = edges_[near_[k]];
    const core::Vec2 ea = to_m(e.a);
    const core::Vec2 eb = to_m(e.b);
    const core::Vec2 ed = eb - ea;
    const double elen = norm(ed);
    if (elen <= 0.0 || dot(ed, u) <= 0.0) return;
    // Collinear within tolerance: the shorter edge's ends lie on the longer one's line.
    bool collinear = false;
    if (elen >= len) {
      const core::Vec2 eu = (1.0 / elen) * ed;
      collinear = std::abs(cross(eu, pa - ea)) <= tol && std::abs(cross(eu, pb - ea)) <= tol;
    } else {
      collinear = std::abs(cross(u, ea - pa)) <= tol && std::abs(cross(u, eb - pa)) <= tol;
    }
    if (!collinear) return;
    const double s0 = std::max(0.0, dot(ea - pa, u));
    const double s1 = std::min(len, dot(eb - pa, u));
    if (s1 <= s0) return;
    total += s1 - s0;
    if (e.label == EdgeLabel::kSolid) spans_.emplace_back(s0, s1);
  });
  std::sort(spans_.begin(), spans_.end());
  return total;
}

MergeStats RegionMerger::merge(SafeRegion& region, const LabelledRing& f) {
  MergeStats stats;
  if (f.size() < 3) return stats;
  index_inputs(region, f);
  ClipperLib::Clipper clipper;
  clipper.PreserveCollinear(true);
  for (const LabelledRing& r : region.rings) (void)clipper.AddPath(r.path, ClipperLib::ptSubject, true);
  (void)clipper.AddPath(f.path, ClipperLib::ptClip, true);
  ClipperLib::Paths out;
  if (!clipper.Execute(ClipperLib::ctUnion, out, ClipperLib::pftPositive, ClipperLib::pftPositive)) return stats;
  const double min_area_mm2 = params_.min_ring_area_m2 * kMillimetresPerMetre * kMillimetresPerMetre;
  std::vector<LabelledRing> rings;
  rings.reserve(out.size());
  for (ClipperLib::Path& p : out) {
    if (p.size() < 3) continue;
    LabelledRing r;
    r.path.reserve(p.size());
    r.labels.reserve(p.size());
    for (std::size_t i = 0; i < p.size(); ++i) {
      label_edge(p[i], p[i + 1 == p.size() ? 0 : i + 1], stats);
      for (const auto& [point, label] : pieces_) {
        r.path.push_back(point);
        r.labels.push_back(label);
      }
    }
    stats.fused_vertices += fuser_.fuse(r);
    if (r.size() < 3 || std::abs(ClipperLib::Area(r.path)) < min_area_mm2) {
      ++stats.dropped_rings;
      continue;
    }
    stats.output_edges += r.size();
    rings.push_back(std::move(r));
  }
  region.rings = std::move(rings);
  return stats;
}

}  // namespace nbvscout::layout
