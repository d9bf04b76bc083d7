#include "offboard/layout/local_model_builder.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace nbvscout::layout {

namespace {

constexpr double kBearingTol = 1e-9;
constexpr double kPointTol = 1e-7;
constexpr double kWindowTol = 1e-6;  // bearings are stored as float
constexpr double kPositionTol = 1e-3;  // m: the scans of a view share the sensor's position
constexpr double kCoverTol = 1e-3;     // rad: a fov edge must lie this far inside another scan's fov

core::Vec2 beam_point(const core::Scan& scan, std::size_t i) {
  return core::polar(static_cast<double>(scan.range[i]), scan.bearing(i));
}

// Range along bearing `beta` to the line through p0 and p1.
double ray_range(core::Vec2 p0, core::Vec2 p1, double beta) {
  const core::Vec2 e{std::cos(beta), std::sin(beta)};
  const core::Vec2 d = p1 - p0;
  const double denom = cross(e, d);
  if (std::abs(denom) < 1e-15) return std::min(norm(p0), norm(p1));
  return cross(p0, d) / denom;
}

}  // namespace

LocalModelBuilder::LocalModelBuilder(const SensingModel& sensing, const LocalModelParams& params)
    : sensing_(sensing), params_(params) {}

bool LocalModelBuilder::window(const core::Scan& scan, std::size_t& first, std::size_t& last) const {
  const std::size_t n = std::min<std::size_t>(scan.count, core::Scan::capacity());
  const double half = 0.5 * sensing_.fov_rad;
  first = n;
  last = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const double b = scan.bearing(i);
    if (b < -half - kWindowTol || b > half + kWindowTol) continue;
    first = std::min(first, i);
    last = i;
  }
  return n >= 2 && first < last;
}

void LocalModelBuilder::add_scan_sources(const core::Scan& scan, std::size_t first, std::size_t last, double rotation) {
  // A run of beams that saw no object within range is a ray seen free up
  // to R at each of its ends (inside the run the spirals stay above R).
  const double log_r = std::log(sensing_.max_range_m);
  for (std::size_t i = first; i <= last; ++i) {
    const double b = core::wrap_angle(scan.bearing(i) + rotation);
    if (scan.valid(i) && scan.range[i] > 0.0F) {
      const double r = static_cast<double>(scan.range[i]);
      sources_.push_back(Source{b, std::log(r), r >= sensing_.max_range_m});
    } else if (scan.beyond(i) && (i == first || i == last || !scan.beyond(i - 1) || !scan.beyond(i + 1))) {
      sources_.push_back(Source{b, log_r, true});
    }
  }
}

void LocalModelBuilder::build(const core::Scan& scan, const fit::FitResult& fit, LocalModel& out) {
  out.segments.clear();
  out.points.clear();
  out.region.clear();
  out.labels.clear();
  out.small_objects.clear();
  out.stamp_s = scan.stamp_s;
  out.valid_beams = 0;
  pieces_.clear();
  std::size_t first = 0;
  std::size_t last = 0;
  if (!window(scan, first, last)) return;
  flat_rad_ = std::abs(static_cast<double>(scan.angle_increment));
  std::uint16_t valid = 0;
  std::uint16_t beyond = 0;
  for (std::size_t i = first; i <= last; ++i) {
    if (scan.valid(i)) ++valid;
    if (scan.beyond(i)) ++beyond;
  }
  out.valid_beams = valid;
  small_beam_.assign(scan.count, 0);
  find_small_objects(scan, first, last, out);
  add_segments(scan, fit, first, last, scan.bearing(first), scan.bearing(last), out);
  if (valid + beyond < params_.min_valid_beams) return;
  sources_.clear();
  add_scan_sources(scan, first, last, 0.0);
  // A field-of-view edge beam that saw nothing: a wall may cross that ray
  // anywhere beyond the robot's clear radius and run into the fov grazing.
  const double clear_log = std::log(std::max(sensing_.min_range_m, params_.clear_radius_m));
  for (const std::size_t edge : {first, last}) {
    if (!scan.valid(edge) && !scan.beyond(edge)) sources_.push_back(Source{scan.bearing(edge), clear_log});
  }
  for (const Piece& p : pieces_) {
    sources_.push_back(Source{p.t0, std::log(norm(p.p0)), true});
    sources_.push_back(Source{p.t1, std::log(norm(p.p1)), true});
  }
  std::sort(sources_.begin(), sources_.end(),
            [](const Source& a, const Source& b) { return a.bearing < b.bearing; });
  std::sort(pieces_.begin(), pieces_.end(), [](const Piece& a, const Piece& b) { return a.t0 < b.t0; });
  profile(scan.bearing(first), scan.bearing(last), false, out);
}

bool LocalModelBuilder::build_view(std::span<const core::Scan* const> scans, std::span<const fit::FitResult* const> fits,
                                   std::span<const core::Pose2> poses, LocalModel& out) {
  out.segments.clear();
  out.points.clear();
  out.region.clear();
  out.labels.clear();
  out.small_objects.clear();
  out.valid_beams = 0;
  pieces_.clear();
  sources_.clear();
  const std::size_t k = scans.size();
  if (k == 0 || fits.size() != k || poses.size() != k || sensing_.min_range_m > 0.0) return false;
  out.stamp_s = scans[0]->stamp_s;
  // Every fov edge strictly inside another scan's field of view, and one position.
  const double half = 0.5 * sensing_.fov_rad;
  for (std::size_t a = 0; a < k; ++a) {
    if (norm(poses[a].translation() - poses[0].translation()) > kPositionTol) return false;
    for (const double edge : {poses[a].theta - half, poses[a].theta + half}) {
      bool covered = false;
      for (std::size_t b = 0; b < k && !covered; ++b) {
        covered = b != a && std::abs(core::wrap_angle(edge - poses[b].theta)) < half - kCoverTol;
      }
      if (!covered) return false;
    }
  }
  std::uint32_t valid = 0;
  std::uint32_t beyond = 0;
  flat_rad_ = 0.0;
  std::uint16_t polylines = 0;
  for (std::size_t a = 0; a < k; ++a) {
    const core::Scan& scan = *scans[a];
    std::size_t first = 0;
    std::size_t last = 0;
    if (!window(scan, first, last)) continue;
    flat_rad_ = std::max(flat_rad_, std::abs(static_cast<double>(scan.angle_increment)));
    for (std::size_t i = first; i <= last; ++i) {
      if (scan.valid(i)) ++valid;
      if (scan.beyond(i)) ++beyond;
    }
    const std::size_t seg0 = out.segments.size();
    const std::size_t pt0 = out.points.size();
    const std::size_t obj0 = out.small_objects.size();
    const std::size_t piece0 = pieces_.size();
    small_beam_.assign(scan.count, 0);
    find_small_objects(scan, first, last, out);
    // Scan a's pieces only where it looks nearest its centre (half way to
    // the next scan's heading on either side, and two beams more), so that
    // two noisy fits of one wall do not take turns along f's boundary.
    double cw = 2.0 * std::numbers::pi;
    double ccw = 2.0 * std::numbers::pi;
    for (std::size_t b = 0; b < k; ++b) {
      if (b == a) continue;
      double d = core::wrap_angle(poses[b].theta - poses[a].theta);
      if (d <= 0.0) d += 2.0 * std::numbers::pi;
      ccw = std::min(ccw, d);
      cw = std::min(cw, 2.0 * std::numbers::pi - d);
    }
    const double margin = 2.0 * std::abs(static_cast<double>(scan.angle_increment));
    add_segments(scan, *fits[a], first, last, std::max(scan.bearing(first), -0.5 * cw - margin),
                 std::min(scan.bearing(last), 0.5 * ccw + margin), out);
    add_scan_sources(scan, first, last, poses[a].theta);
    const core::Pose2 turn{0.0, 0.0, poses[a].theta};
    for (std::size_t i = seg0; i < out.segments.size(); ++i) {
      LocalSegment& sg = out.segments[i];
      sg.a = turn.apply(sg.a);
      sg.b = turn.apply(sg.b);
      sg.polyline = static_cast<std::uint16_t>(sg.polyline + polylines);
    }
    for (std::size_t i = pt0; i < out.points.size(); ++i) {
      out.points[i].p = turn.apply(out.points[i].p);
      out.points[i].tangent = turn.rotate(out.points[i].tangent);
    }
    for (std::size_t i = obj0; i < out.small_objects.size(); ++i) {
      out.small_objects[i].centre = turn.apply(out.small_objects[i].centre);
    }
    polylines = static_cast<std::uint16_t>(polylines + fits[a]->polylines.size());
    // Pieces into the view frame; one that crosses the bearing +-pi is cut there.
    const std::size_t piece_end = pieces_.size();
    for (std::size_t i = piece0; i < piece_end; ++i) {
      Piece& p = pieces_[i];
      p.p0 = turn.apply(p.p0);
      p.p1 = turn.apply(p.p1);
      p.t0 = bearing(p.p0);
      p.t1 = bearing(p.p1);
      if (p.t1 >= p.t0) continue;
      const core::Vec2 seam = core::polar(ray_range(p.p0, p.p1, std::numbers::pi), std::numbers::pi);
      const Piece after{seam, p.p1, -std::numbers::pi, p.t1};
      p.p1 = seam;
      p.t1 = std::numbers::pi;
      pieces_.push_back(after);
    }
  }
  out.valid_beams = static_cast<std::uint16_t>(std::min<std::uint32_t>(valid, UINT16_MAX));
  if (valid + beyond < params_.min_valid_beams) return true;
  for (const Piece& p : pieces_) {
    sources_.push_back(Source{p.t0, std::log(norm(p.p0)), true});
    sources_.push_back(Source{p.t1, std::log(norm(p.p1)), true});
  }
  // The spirals wrap round: each source also one turn before and after.
  const std::size_t n = sources_.size();
  for (std::size_t i = 0; i < n; ++i) {
    sources_.push_back(Source{sources_[i].bearing - 2.0 * std::numbers::pi, sources_[i].log_range, sources_[i].seen_ray});
    sources_.push_back(Source{sources_[i].bearing + 2.0 * std::numbers::pi, sources_[i].log_range, sources_[i].seen_ray});
  }
  std::sort(sources_.begin(), sources_.end(),
            [](const Source& a, const Source& b) { return a.bearing < b.bearing; });
  std::sort(pieces_.begin(), pieces_.end(), [](const Piece& a, const Piece& b) { return a.t0 < b.t0; });
  profile(-std::numbers::pi, std::numbers::pi, true, out);
  return true;
}

void LocalModelBuilder::find_small_objects(const core::Scan& scan, std::size_t first, std::size_t last,
                                           LocalModel& out) {
  const double inc = std::abs(static_cast<double>(scan.angle_increment));
  const auto farther_beside = [&](std::size_t beam, int step, double range) {
    for (std::size_t k = 1; k <= params_.small_object_search_beams; ++k) {
      const auto nb = static_cast<std::ptrdiff_t>(beam) + step * static_cast<std::ptrdiff_t>(k);
      if (nb < static_cast<std::ptrdiff_t>(first) || nb > static_cast<std::ptrdiff_t>(last)) return false;
      const auto b = static_cast<std::size_t>(nb);
      if (scan.beyond(b)) return sensing_.max_range_m >= range + params_.small_object_min_depth_m;
      if (scan.valid(b)) return static_cast<double>(scan.range[b]) >= range + params_.small_object_min_depth_m;
    }
    return true;
  };
  std::size_t i = first;
  while (i <= last) {
    if (!scan.valid(i)) {
      ++i;
      continue;
    }
    std::size_t e = i;
    while (e + 1 <= last && scan.valid(e + 1)) {
      const double r = static_cast<double>(scan.range[e]);
      const double join = std::max(params_.small_object_join_m, 2.5 * r * inc);
      if (norm(beam_point(scan, e + 1) - beam_point(scan, e)) > join) break;
      ++e;
    }
    core::Vec2 lo{std::numeric_limits<double>::max(), std::numeric_limits<double>::max()};
    core::Vec2 hi{-lo.x, -lo.y};
    core::Vec2 sum{};
    double min_r = std::numeric_limits<double>::max();
    double max_r = 0.0;
    for (std::size_t k = i; k <= e; ++k) {
      const core::Vec2 p = beam_point(scan, k);
      lo = {std::min(lo.x, p.x), std::min(lo.y, p.y)};
      hi = {std::max(hi.x, p.x), std::max(hi.y, p.y)};
      sum = sum + p;
      min_r = std::min(min_r, static_cast<double>(scan.range[k]));
      max_r = std::max(max_r, static_cast<double>(scan.range[k]));
    }
    const bool small = norm(hi - lo) <= params_.small_object_max_size_m && i > first && e < last &&
                       max_r <= sensing_.max_range_m && min_r >= sensing_.min_range_m &&
                       farther_beside(i, -1, max_r) && farther_beside(e, +1, max_r);
    if (small) {
      const core::Vec2 centre = (1.0 / static_cast<double>(e - i + 1)) * sum;
      double radius = 0.0;
      for (std::size_t k = i; k <= e; ++k) {
        small_beam_[k] = 1;
        radius = std::max(radius, norm(beam_point(scan, k) - centre));
      }
      out.small_objects.push_back(SmallObject{centre, radius, 1});
    }
    i = e + 1;
  }
}

bool LocalModelBuilder::real_end(const core::Scan& scan, std::size_t beam, int step, std::size_t first,
                                 std::size_t last, core::Vec2 end, core::Vec2 along, double& half_gap) const {
  half_gap = 0.0;
  if ((step < 0 && beam <= first) || (step > 0 && beam >= last)) return false;
  const double re = norm(end);
  if (re > sensing_.max_range_m || re < sensing_.min_range_m || re <= 0.0) return false;
  const double len = norm(along);
  if (len <= 0.0) return false;
  const core::Vec2 u = (1.0 / len) * along;
  // |sin(ray, segment)| = cos(incidence) must be >= cos(eta), and the beams
  // must be close along the surface there: r dphi / cos(incidence).
  const double cos_incidence = std::abs(cross((1.0 / re) * end, u));
  if (cos_incidence < std::cos(sensing_.max_incidence_rad)) return false;
  const double spacing = re * std::abs(static_cast<double>(scan.angle_increment)) / cos_incidence;
  if (spacing > params_.real_end_max_spacing_m) return false;
  // The surface going straight on must have been observable on the next
  // beam: within eta and within R. Beyond eta a beam returns nothing, as
  // beyond R, so an end at the incidence limit says nothing of the surface.
  const double next_bearing = scan.bearing(static_cast<std::size_t>(static_cast<std::ptrdiff_t>(beam) + step));
  const core::Vec2 ray{std::cos(next_bearing), std::sin(next_bearing)};
  const double den = cross(ray, u);
  const double cos_next = std::abs(den);
  const double t_next = std::abs(den) > 1e-12 ? cross(end, u) / den : -1.0;  // range of the continuation on that beam
  if (cos_next < std::cos(sensing_.max_incidence_rad) || !(t_next > 0.0) || t_next > sensing_.max_range_m) {
    return false;
  }
  half_gap = 0.5 * spacing;
  for (std::size_t k = 1; k <= params_.small_object_search_beams; ++k) {
    const auto nb = static_cast<std::ptrdiff_t>(beam) + step * static_cast<std::ptrdiff_t>(k);
    if (nb < static_cast<std::ptrdiff_t>(first) || nb > static_cast<std::ptrdiff_t>(last)) return false;
    const auto b = static_cast<std::size_t>(nb);
    // A beam that returned beyond R is at least R away: the surface may go on out of range.
    if (scan.beyond(b)) return sensing_.max_range_m >= re + params_.real_end_jump_m;
    if (scan.valid(b)) return static_cast<double>(scan.range[b]) >= re + params_.real_end_jump_m;
  }
  return true;
}

void LocalModelBuilder::add_segments(const core::Scan& scan, const fit::FitResult& fit, std::size_t first,
                                     std::size_t last, double lo, double hi, LocalModel& out) {
  for (std::size_t k = 0; k < fit.polylines.size(); ++k) {
    const fit::Polyline& pl = fit.polylines[k];
    if (pl.vertex_count < 2 || pl.last_beam < first || pl.first_beam > last) continue;
    const auto vs = fit.vertices_of(pl);
    const auto v = [&](std::size_t j) { return core::Vec2{static_cast<double>(vs[j].x), static_cast<double>(vs[j].y)}; };
    const bool small = small_beam_[pl.first_beam] != 0 && small_beam_[pl.last_beam] != 0;
    const std::size_t m = vs.size();
    double first_gap = 0.0;
    double last_gap = 0.0;
    const bool first_real = real_end(scan, pl.first_beam, -1, first, last, v(0), v(1) - v(0), first_gap);
    const bool last_real = real_end(scan, pl.last_beam, +1, first, last, v(m - 1), v(m - 1) - v(m - 2), last_gap);
    if (!small) {
      const std::size_t first_point = out.points.size();
      for (std::size_t beam = pl.first_beam; beam <= pl.last_beam; ++beam) {
        if (!scan.valid(beam)) continue;
        const core::Vec2 q = beam_point(scan, beam);
        double best = std::numeric_limits<double>::max();
        core::Vec2 tangent{};
        for (std::size_t j = 0; j + 1 < m; ++j) {
          const core::Vec2 d = v(j + 1) - v(j);
          const double len = norm(d);
          if (len <= 0.0) continue;
          const double t = std::clamp(dot(q - v(j), d) / (len * len), 0.0, 1.0);
          const double dist = norm(q - (v(j) + t * d));
          if (dist < best) {
            best = dist;
            tangent = (1.0 / len) * d;
          }
        }
        if (best < std::numeric_limits<double>::max()) out.points.push_back(SurfacePoint{q, tangent, 0.0});
      }
      // Each point stands for half the gap to each neighbour on its polyline.
      constexpr double kMaxWeight = 0.2;
      for (std::size_t i = first_point; i < out.points.size(); ++i) {
        double w = 0.0;
        if (i > first_point) w += 0.5 * std::min(kMaxWeight, norm(out.points[i].p - out.points[i - 1].p));
        if (i + 1 < out.points.size()) w += 0.5 * std::min(kMaxWeight, norm(out.points[i + 1].p - out.points[i].p));
        out.points[i].weight_m = w;
      }
    }
    for (std::size_t j = 0; j + 1 < m; ++j) {
      LocalSegment s;
      s.a = v(j);
      s.b = v(j + 1);
      s.polyline = static_cast<std::uint16_t>(k);
      s.a_real_end = j == 0 && first_real;
      s.b_real_end = j + 2 == m && last_real;
      if (s.a_real_end) s.a_half_gap_m = first_gap;
      if (s.b_real_end) s.b_half_gap_m = last_gap;
      s.small_object = small;
      out.segments.push_back(s);
      if (!small) add_pieces(s.a, s.b, lo, hi);
    }
  }
}

void LocalModelBuilder::add_pieces(core::Vec2 a, core::Vec2 b, double lo, double hi) {
  const core::Vec2 d = b - a;
  const double len = norm(d);
  if (len < 1e-6 || cross(a, b) <= 0.0) return;  // degenerate, or facing away from the sensor
  const core::Vec2 u = (1.0 / len) * d;
  const double h = cross(a, u);  // distance from the sensor to the line, > 0 here
  const double sa = dot(a, u);
  const core::Vec2 foot = a - sa * u;
  const double big_r = sensing_.max_range_m;
  if (h >= big_r) return;
  const double m = std::min(h * std::tan(sensing_.max_incidence_rad), std::sqrt(big_r * big_r - h * h));
  const double s0 = std::max(sa, -m);
  const double s1 = std::min(sa + len, m);
  if (s1 <= s0) return;
  double cut0 = 0.0;
  double cut1 = 0.0;  // the part of the line inside the disk of radius r: (cut0, cut1)
  const double small_r = sensing_.min_range_m;
  if (small_r > h) {
    const double q = std::sqrt(small_r * small_r - h * h);
    cut0 = -q;
    cut1 = q;
  }
  const auto emit = [&](double from, double to) {
    if (to - from <= 1e-6) return;
    Piece p{foot + from * u, foot + to * u, 0.0, 0.0};
    p.t0 = bearing(p.p0);
    p.t1 = bearing(p.p1);
    if (p.t1 <= lo || p.t0 >= hi || p.t1 - p.t0 <= kBearingTol) return;
    if (p.t0 < lo) {
      const core::Vec2 q = core::polar(ray_range(p.p0, p.p1, lo), lo);
      p.p0 = q;
      p.t0 = lo;
    }
    if (p.t1 > hi) {
      const core::Vec2 q = core::polar(ray_range(p.p0, p.p1, hi), hi);
      p.p1 = q;
      p.t1 = hi;
    }
    pieces_.push_back(p);
  };
  if (cut1 > cut0) {
    emit(s0, std::min(s1, cut0));
    emit(std::max(s0, cut1), s1);
  } else {
    emit(s0, s1);
  }
}

void LocalModelBuilder::profile(double lo, double hi, bool full_circle, LocalModel& out) {
  const double step = params_.free_curve_step_rad;
  bearings_.clear();
  bearings_.push_back(lo);
  bearings_.push_back(hi);
  for (const Source& s : sources_) {
    for (const double t : {s.bearing - flat_rad_, s.bearing, s.bearing + flat_rad_}) {
      if (t > lo && t < hi) bearings_.push_back(t);
    }
  }
  std::sort(bearings_.begin(), bearings_.end());
  // Unique within tolerance, then subdivide long steps.
  std::vector<double>& b = bearings_;
  std::size_t w = 0;
  for (std::size_t i = 1; i < b.size(); ++i) {
    if (b[i] - b[w] > kWindowTol) b[++w] = b[i];
  }
  b.resize(w + 1);
  gap_.clear();
  for (std::size_t i = 0; i + 1 < b.size(); ++i) {
    gap_.push_back(b[i]);
    const double span = b[i + 1] - b[i];
    if (span > step) {
      const auto parts = static_cast<std::size_t>(std::ceil(span / step));
      for (std::size_t k = 1; k < parts; ++k) {
        gap_.push_back(b[i] + span * static_cast<double>(k) / static_cast<double>(parts));
      }
    }
  }
  gap_.push_back(b.back());
  b.swap(gap_);
  const std::size_t ns = b.size();

  // Lower envelope of the spirals, in ln rho: forward and backward sweeps
  // from each source's flat top's ends, then the flat tops themselves. A
  // sweep passing a seen ray forgets the spirals from behind it.
  const double k = std::tan(sensing_.max_incidence_rad);
  const double dt = flat_rad_;
  const double inf = std::numeric_limits<double>::infinity();
  gap_.assign(ns, inf);
  double best = inf;
  double cutoff = -inf;
  std::size_t j = 0;
  std::size_t jr = 0;
  for (std::size_t i = 0; i < ns; ++i) {
    for (; jr < sources_.size() && sources_[jr].bearing <= b[i] + kBearingTol; ++jr) {
      if (!sources_[jr].seen_ray) continue;
      best = inf;
      cutoff = sources_[jr].bearing;
    }
    for (; j < sources_.size() && sources_[j].bearing + dt <= b[i] + kBearingTol; ++j) {
      if (sources_[j].bearing < cutoff - kBearingTol) continue;
      best = std::min(best, sources_[j].log_range - k * (sources_[j].bearing + dt));
    }
    gap_[i] = best + k * b[i];
  }
  best = inf;
  cutoff = inf;
  auto jb = static_cast<std::ptrdiff_t>(sources_.size()) - 1;
  auto jbr = jb;
  for (std::size_t ii = ns; ii-- > 0;) {
    for (; jbr >= 0 && sources_[static_cast<std::size_t>(jbr)].bearing >= b[ii] - kBearingTol; --jbr) {
      if (!sources_[static_cast<std::size_t>(jbr)].seen_ray) continue;
      best = inf;
      cutoff = sources_[static_cast<std::size_t>(jbr)].bearing;
    }
    for (; jb >= 0 && sources_[static_cast<std::size_t>(jb)].bearing - dt >= b[ii] - kBearingTol; --jb) {
      const Source& s = sources_[static_cast<std::size_t>(jb)];
      if (s.bearing > cutoff + kBearingTol) continue;
      best = std::min(best, s.log_range + k * (s.bearing - dt));
    }
    gap_[ii] = std::min(gap_[ii], best - k * b[ii]);
  }
  std::size_t w0 = 0;
  for (std::size_t i = 0; i < ns; ++i) {
    while (w0 < sources_.size() && sources_[w0].bearing < b[i] - dt - kBearingTol) ++w0;
    for (std::size_t q = w0; q < sources_.size() && sources_[q].bearing <= b[i] + dt + kBearingTol; ++q) {
      gap_[i] = std::min(gap_[i], sources_[q].log_range);
    }
    gap_[i] = std::min(sensing_.max_range_m, std::exp(std::min(gap_[i], 700.0)));
  }

  // Owner of each interval: the nearest piece covering its middle, or -1.
  owner_.assign(ns - 1, -1);
  for (std::size_t i = 0; i + 1 < ns; ++i) {
    const double mid = 0.5 * (b[i] + b[i + 1]);
    double nearest = inf;
    for (std::size_t p = 0; p < pieces_.size() && pieces_[p].t0 <= mid; ++p) {
      if (pieces_[p].t1 < mid) continue;
      const double r = ray_range(pieces_[p].p0, pieces_[p].p1, mid);
      if (r > 0.0 && r < nearest) {
        nearest = r;
        owner_[i] = static_cast<int>(p);
      }
    }
  }

  const double r_min = sensing_.min_range_m;
  incoming_.clear();
  std::vector<core::Vec2>& ring = out.region;
  const auto push = [&](core::Vec2 q, EdgeLabel in) {
    if (!ring.empty() && norm(q - ring.back()) < kPointTol) return;
    ring.push_back(q);
    incoming_.push_back(in);
  };
  if (r_min <= 0.0 && !full_circle) push(core::Vec2{0.0, 0.0}, EdgeLabel::kFree);
  for (std::size_t i = 0; i + 1 < ns; ++i) {
    const int o = owner_[i];
    double ra = gap_[i];
    double rb = gap_[i + 1];
    if (o >= 0) {
      const Piece& p = pieces_[static_cast<std::size_t>(o)];
      ra = ray_range(p.p0, p.p1, b[i]);
      rb = ray_range(p.p0, p.p1, b[i + 1]);
    }
    push(core::polar(std::max(ra, r_min), b[i]), EdgeLabel::kFree);
    push(core::polar(std::max(rb, r_min), b[i + 1]), o >= 0 ? EdgeLabel::kSolid : EdgeLabel::kFree);
  }
  if (r_min > 0.0) {
    for (std::size_t i = ns; i-- > 0;) push(core::polar(r_min, b[i]), EdgeLabel::kFree);
  }
  EdgeLabel closing = EdgeLabel::kFree;
  if (ring.size() > 1 && norm(ring.front() - ring.back()) < kPointTol) {
    closing = incoming_.back();
    ring.pop_back();
    incoming_.pop_back();
  }
  if (ring.size() < 3) {
    ring.clear();
    return;
  }
  incoming_[0] = closing;
  out.labels.resize(ring.size());
  for (std::size_t i = 0; i < ring.size(); ++i) out.labels[i] = incoming_[(i + 1) % ring.size()];
}

}  // namespace nbvscout::layout
