#include "offboard/layout/model_aligner.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "core/angle.hpp"
#include "core/pose_trig.hpp"

namespace nbvscout::layout {

namespace {

constexpr std::size_t kBuckets = 180;
constexpr double kOverlapSlack = 0.1;       // m, ends of a sampled pair may overhang their match
constexpr double kMinModelSegment = 0.05;   // m
constexpr double kReachMargin = 1.0;        // m, beyond the local model's extent

std::size_t bucket_of(double angle) {
  const double a = core::wrap_angle_positive(angle);
  return std::min(kBuckets - 1, static_cast<std::size_t>(a / core::kTwoPi * static_cast<double>(kBuckets)));
}

std::uint64_t pose_key(const core::Pose2& p) {
  const auto q = [](double v, double step) { return static_cast<std::uint64_t>(static_cast<std::int64_t>(std::llround(v / step))); };
  std::uint64_t h = q(p.x, 0.02) * 0x9e3779b97f4a7c15ULL;
  h ^= q(p.y, 0.02) + 0x7f4a7c159e3779b9ULL + (h << 6) + (h >> 2);
  h ^= q(p.theta, 0.0035) + 0x94d049bb133111ebULL + (h << 6) + (h >> 2);
  return h;
}

double cauchy(double r, double scale) {
  const double z = r / scale;
  return 1.0 / (1.0 + z * z);
}

}  // namespace

ModelAligner::ModelAligner(const AlignParams& params)
    : params_(params), rng_(params.seed), grid_(1.0), buckets_(kBuckets) {}

void ModelAligner::set_model(const SafeRegion& region) {
  std::vector<ModelSegment> segs;
  region.solid_segments(kMinModelSegment, segs);
  set_model(segs);
}

void ModelAligner::set_model(std::span<const ModelSegment> segs, std::span<const std::uint32_t> owners) {
  model_.clear();
  model_a_.clear();
  model_b_.clear();
  model_slot_.clear();
  owners_.clear();
  const bool owned = owners.size() == segs.size() && !segs.empty();
  for (std::size_t k = 0; k < segs.size(); ++k) {
    const ModelSegment& m = segs[k];
    if (norm(m.b - m.a) < kMinModelSegment) continue;
    if (owned) {
      // Owners come in runs (a view's segments together): a linear search from the back is short.
      auto it = std::find(owners_.rbegin(), owners_.rend(), owners[k]);
      if (it == owners_.rend()) {
        owners_.push_back(owners[k]);
        model_slot_.push_back(static_cast<std::uint32_t>(owners_.size() - 1));
      } else {
        model_slot_.push_back(static_cast<std::uint32_t>(std::distance(it, owners_.rend()) - 1));
      }
    }
    Seg s;
    s.a = m.a;
    s.b = m.b;
    s.length = norm(m.b - m.a);
    s.u = (1.0 / s.length) * (m.b - m.a);
    s.n = perp(s.u);
    s.c = dot(s.n, s.a);
    s.angle = bearing(s.u);
    s.a_end = m.a_terminal;
    s.b_end = m.b_terminal;
    s.a_tip = s.a - m.a_half_gap_m * s.u;
    s.b_tip = s.b + m.b_half_gap_m * s.u;
    model_.push_back(s);
    model_a_.push_back(m.a);
    model_b_.push_back(m.b);
  }
  grid_.build(model_a_, model_b_);
}

void ModelAligner::prepare_local(const LocalModel& local) {
  local_.clear();
  cumulative_.clear();
  double total = 0.0;
  for (const LocalSegment& l : local.segments) {
    if (l.small_object) continue;
    const double len = norm(l.b - l.a);
    if (len < params_.min_segment_length_m || len <= 0.0) continue;
    if (norm(l.a) > params_.max_match_range_m || norm(l.b) > params_.max_match_range_m) continue;
    Seg s;
    s.a = l.a;
    s.b = l.b;
    s.length = len;
    s.u = (1.0 / len) * (l.b - l.a);
    s.n = perp(s.u);
    s.c = dot(s.n, s.a);
    s.angle = bearing(s.u);
    s.a_end = l.a_real_end;
    s.b_end = l.b_real_end;
    s.a_tip = s.a - l.a_half_gap_m * s.u;
    s.b_tip = s.b + l.b_half_gap_m * s.u;
    local_.push_back(s);
    total += len;
    cumulative_.push_back(total);
  }
}

void ModelAligner::gather_candidates(const core::Pose2& prior) {
  double reach = 0.0;
  for (const Seg& s : local_) reach = std::max({reach, norm(s.a), norm(s.b)});
  reach += params_.translation_gate_m + kReachMargin;
  candidates_.clear();
  for (auto& b : buckets_) b.clear();
  const core::Vec2 c = prior.translation();
  grid_.query(core::Vec2{c.x - reach, c.y - reach}, core::Vec2{c.x + reach, c.y + reach}, [&](std::size_t i) {
    candidates_.push_back(static_cast<std::uint32_t>(i));
    buckets_[bucket_of(model_[i].angle)].push_back(static_cast<std::uint32_t>(i));
  });
}

double ModelAligner::match_segment(const Seg& u, const core::Pose2& pose, double tol, LinePoseSolver* solver,
                                   double& sq_sum, double& weight_sum, std::vector<LinePoseSolver>* by_owner) {
  const core::PoseTrig trig(pose);
  const core::Vec2 pa = trig.apply(u.a);
  const core::Vec2 pb = trig.apply(u.b);
  const core::Vec2 dir = trig.rotate(u.u);
  const double cos_tol = std::cos(params_.match_angle_rad);
  double matched = 0.0;
  near_.clear();
  grid_.query(core::Vec2{std::min(pa.x, pb.x) - tol, std::min(pa.y, pb.y) - tol},
              core::Vec2{std::max(pa.x, pb.x) + tol, std::max(pa.y, pb.y) + tol},
              [&](std::size_t i) { near_.push_back(static_cast<std::uint32_t>(i)); });
  for (const std::uint32_t i : near_) {
    const Seg& v = model_[i];
    if (dot(dir, v.u) < cos_tol) continue;
    const double sa = dot(pa - v.a, v.u);
    const double sb = dot(pb - v.a, v.u);
    if (sb <= sa) continue;
    const double s0 = std::max(sa, 0.0);
    const double s1 = std::min(sb, v.length);
    if (s1 <= s0) continue;
    const double l0 = (s0 - sa) / (sb - sa);
    const double l1 = (s1 - sa) / (sb - sa);
    const double da = dot(v.n, pa) - v.c;
    const double db = dot(v.n, pb) - v.c;
    const double d0 = da + l0 * (db - da);
    const double d1 = da + l1 * (db - da);
    if (std::abs(d0) > tol || std::abs(d1) > tol) continue;
    const double overlap = (l1 - l0) * u.length;
    matched += overlap;
    sq_sum += overlap * (d0 * d0 + d0 * d1 + d1 * d1) / 3.0;
    weight_sum += overlap;
    if (solver != nullptr) {
      const core::Vec2 p0 = u.a + l0 * (u.b - u.a);
      const core::Vec2 p1 = u.a + l1 * (u.b - u.a);
      const core::Vec2 pm = 0.5 * (p0 + p1);
      const double scale = 0.5 * tol;
      const double w0 = overlap / 6.0 * cauchy(d0, scale);
      const double wm = 4.0 * overlap / 6.0 * cauchy(0.5 * (d0 + d1), scale);
      const double w1 = overlap / 6.0 * cauchy(d1, scale);
      solver->add(p0, v.n, v.c, w0);
      solver->add(pm, v.n, v.c, wm);
      solver->add(p1, v.n, v.c, w1);
      if (by_owner != nullptr && i < model_slot_.size()) {
        LinePoseSolver& o = (*by_owner)[model_slot_[i]];
        o.add(p0, v.n, v.c, w0);
        o.add(pm, v.n, v.c, wm);
        o.add(p1, v.n, v.c, w1);
      }
    }
  }
  return std::min(matched, u.length);
}

double ModelAligner::prior_penalty(const core::Pose2& pose, const core::Pose2& prior) const {
  const double dr = core::wrap_angle_fast(pose.theta - prior.theta) / params_.prior_rotation_sigma_rad;
  const double dt = norm(pose.translation() - prior.translation()) / params_.prior_translation_sigma_m;
  return params_.prior_weight_m * 0.5 * (dr * dr + dt * dt);
}

double ModelAligner::quick_score(const core::Pose2& pose) {
  double sq = 0.0;
  double w = 0.0;
  double score = 0.0;
  for (const Seg& u : local_) score += match_segment(u, pose, params_.coarse_match_distance_m, nullptr, sq, w);
  return score;
}

void ModelAligner::consider(const core::Pose2& pose, const core::Pose2& prior) {
  if (std::abs(core::wrap_angle_fast(pose.theta - prior.theta)) > params_.rotation_gate_rad) return;
  if (norm(pose.translation() - prior.translation()) > params_.translation_gate_m) return;
  if (!seen_.insert(pose_key(pose)).second) return;
  hypotheses_.push_back(Hypothesis{pose, quick_score(pose) - prior_penalty(pose, prior)});
}

void ModelAligner::sample_hypotheses(const core::Pose2& prior) {
  if (local_.empty() || candidates_.empty()) return;
  const double total = cumulative_.back();
  std::uniform_real_distribution<double> pick(0.0, total);
  const auto draw = [&]() {
    const auto it = std::upper_bound(cumulative_.begin(), cumulative_.end(), pick(rng_));
    return std::min(static_cast<std::size_t>(it - cumulative_.begin()), local_.size() - 1);
  };
  const double sin_min = std::sin(params_.min_pair_angle_rad);
  const double tol = params_.pair_angle_tol_rad;
  const double gate = params_.rotation_gate_rad;
  const auto span = static_cast<std::ptrdiff_t>(std::ceil(tol / (core::kTwoPi / static_cast<double>(kBuckets)))) + 1;
  const auto overlaps = [](const Seg& u, const Seg& v, const core::PoseTrig& pose) {
    const double sa = dot(pose.apply(u.a) - v.a, v.u);
    const double sb = dot(pose.apply(u.b) - v.a, v.u);
    return std::min(sa, sb) < v.length + kOverlapSlack && std::max(sa, sb) > -kOverlapSlack;
  };
  const double gate2 = params_.translation_gate_m * params_.translation_gate_m;
  const auto full = [&]() { return hypotheses_.size() >= params_.max_hypotheses; };
  // Candidates v within the rotation gate of u (the prior's rotation), by bucket.
  const auto for_gated = [&](const Seg& u, auto&& visit) {
    const auto centre = static_cast<std::ptrdiff_t>(bucket_of(u.angle + prior.theta));
    const auto reach = static_cast<std::ptrdiff_t>(std::ceil(gate / (core::kTwoPi / static_cast<double>(kBuckets)))) + 1;
    for (std::ptrdiff_t db = -reach; db <= reach && !full(); ++db) {
      const auto bucket = static_cast<std::size_t>((centre + db + 2 * static_cast<std::ptrdiff_t>(kBuckets)) %
                                                   static_cast<std::ptrdiff_t>(kBuckets));
      for (const std::uint32_t c : buckets_[bucket]) {
        const double theta = core::wrap_angle_fast(model_[c].angle - u.angle);
        if (std::abs(core::wrap_angle_fast(theta - prior.theta)) <= gate) visit(c, theta);
      }
    }
  };
  // Single segments, the longest first: rotation and the perpendicular offset
  // from u -> v, the translation along v from the prior (the paper's parallel
  // case, where no pair of local segments fixes the translation).
  order_.resize(local_.size());
  for (std::size_t i = 0; i < order_.size(); ++i) order_[i] = static_cast<std::uint32_t>(i);
  const std::size_t singles = std::min<std::size_t>(params_.single_segments, order_.size());
  std::partial_sort(order_.begin(), order_.begin() + static_cast<std::ptrdiff_t>(singles), order_.end(),
                    [&](std::uint32_t a, std::uint32_t b) { return local_[a].length > local_[b].length; });
  for (std::size_t k = 0; k < singles && !full(); ++k) {
    const Seg& u = local_[order_[k]];
    const core::Vec2 mid = 0.5 * (u.a + u.b);
    for_gated(u, [&](std::uint32_t c, double theta) {
      const Seg& v = model_[c];
      const core::PoseTrig rot(core::Pose2{prior.x, prior.y, theta});
      const core::Vec2 t = prior.translation() + (v.c - dot(v.n, rot.apply(mid))) * v.n;
      const core::Pose2 h{t.x, t.y, theta};
      if (overlaps(u, v, core::PoseTrig(h))) consider(h, prior);
    });
  }
  if (local_.size() < 2) return;
  std::uint32_t taken = 0;
  for (std::uint32_t draws = 0; taken < params_.samples && draws < 8 * params_.samples && !full(); ++draws) {
    const std::size_t i1 = draw();
    const std::size_t i2 = draw();
    if (i1 == i2) continue;
    const Seg& u1 = local_[i1];
    const Seg& u2 = local_[i2];
    if (std::abs(cross(u1.u, u2.u)) < sin_min) continue;
    ++taken;
    const double du = core::wrap_angle_fast(u2.angle - u1.angle);
    const double w2 = u2.length / (u1.length + u2.length);
    const core::Vec2 m1 = 0.5 * (u1.a + u1.b);
    const core::Vec2 m2 = 0.5 * (u2.a + u2.b);
    for_gated(u1, [&](std::uint32_t c1, double th1) {
      const Seg& v1 = model_[c1];
      // Rotated by th1 (within pair_angle_tol of every hypothesis from v1),
      // for a cheap translation gate before the exact solution.
      const core::PoseTrig rot1(core::Pose2{0.0, 0.0, th1});
      const core::Vec2 r1 = rot1.rotate(m1);
      const core::Vec2 r2 = rot1.rotate(m2);
      const double slack = params_.translation_gate_m + tol * (norm(m1) + norm(m2));
      const auto centre = static_cast<std::ptrdiff_t>(bucket_of(u2.angle + th1));
      for (std::ptrdiff_t db = -span; db <= span; ++db) {
        const auto bucket = static_cast<std::size_t>((centre + db + 2 * static_cast<std::ptrdiff_t>(kBuckets)) %
                                                     static_cast<std::ptrdiff_t>(kBuckets));
        for (const std::uint32_t c2 : buckets_[bucket]) {
          if (c2 == c1) continue;
          const Seg& v2 = model_[c2];
          if (std::abs(core::wrap_angle_fast(core::wrap_angle_fast(v2.angle - v1.angle) - du)) > tol) continue;
          const double det = cross(v1.n, v2.n);
          if (std::abs(det) < 1e-6) continue;
          {
            const double a1 = v1.c - dot(v1.n, r1);
            const double a2 = v2.c - dot(v2.n, r2);
            const core::Vec2 d0 = core::Vec2{(a1 * v2.n.y - a2 * v1.n.y) / det, (v1.n.x * a2 - v2.n.x * a1) / det} -
                            prior.translation();
            if (dot(d0, d0) > slack * slack) continue;
          }
          const double th2 = core::wrap_angle_fast(v2.angle - u2.angle);
          const double theta = core::wrap_angle_fast(th1 + w2 * core::wrap_angle_fast(th2 - th1));
          core::PoseTrig rot(core::Pose2{0.0, 0.0, theta});
          const double b1 = v1.c - dot(v1.n, rot.rotate(m1));
          const double b2 = v2.c - dot(v2.n, rot.rotate(m2));
          const core::Pose2 h{(b1 * v2.n.y - b2 * v1.n.y) / det, (v1.n.x * b2 - v2.n.x * b1) / det, theta};
          const core::Vec2 dt = h.translation() - prior.translation();
          if (dot(dt, dt) > gate2) continue;
          rot.x = h.x;
          rot.y = h.y;
          if (!overlaps(u1, v1, rot) || !overlaps(u2, v2, rot)) continue;
          consider(h, prior);
          if (full()) return;
        }
      }
    });
  }
}

bool ModelAligner::endpoint_offset(const core::Pose2& pose, core::Vec2 direction, double& offset, std::size_t& count) {
  offsets_.clear();
  const double gate = params_.endpoint_gate_m;
  for (const Seg& u : local_) {
    for (int end = 0; end < 2; ++end) {
      if ((end == 0 && !u.a_end) || (end == 1 && !u.b_end)) continue;
      const core::Vec2 q = pose.apply(end == 0 ? u.a_tip : u.b_tip);
      const double phi = u.angle + pose.theta;
      near_.clear();
      grid_.query(core::Vec2{q.x - gate, q.y - gate}, core::Vec2{q.x + gate, q.y + gate},
                  [&](std::size_t i) { near_.push_back(static_cast<std::uint32_t>(i)); });
      for (const std::uint32_t i : near_) {
        const Seg& v = model_[i];
        if (!(end == 0 ? v.a_end : v.b_end)) continue;
        if (std::abs(core::wrap_angle(phi - v.angle)) > params_.match_angle_rad) continue;
        if (std::abs(dot(v.n, q) - v.c) > params_.coarse_match_distance_m) continue;
        const core::Vec2 m = end == 0 ? v.a_tip : v.b_tip;
        const double along = dot(m - q, direction);
        if (std::abs(along) <= gate) offsets_.push_back(along);
      }
    }
  }
  count = offsets_.size();
  if (offsets_.empty()) return false;
  const auto mid = offsets_.begin() + static_cast<std::ptrdiff_t>(offsets_.size() / 2);
  std::nth_element(offsets_.begin(), mid, offsets_.end());
  offset = *mid;
  return true;
}

void ModelAligner::pin_weak_direction(const core::Pose2& pose, const core::Pose2& prior, std::optional<core::Vec2>& pin,
                                      double& target, bool& parallel, AlongSource& along) {
  const TranslationInformation info = solver_.information();
  // The lines' information along their weakest direction, in 1/m^2: the
  // Schur eigenvalue (metres of matched length) over the variance of one
  // matched metre's offset, match_distance_m^2 (a line that close would
  // have matched as well). Degenerate when it is below odometry's,
  // 1 / translation_sigma_m_^2.
  const double line_sigma = params_.match_distance_m;
  const double odometry_information = 1.0 / (translation_sigma_m_ * translation_sigma_m_);
  parallel = info.weak < params_.min_along_information_m ||
             info.weak / (line_sigma * line_sigma) < odometry_information;
  along = AlongSource::kLines;
  pin.reset();
  if (!parallel) return;
  // The lines know d less well than odometry does: their estimate along d
  // (and so the sampled hypothesis') is dropped. Odometry and the matched
  // real ends, if any, give it, each weighted by its inverse variance.
  const core::Vec2 d = info.weak_direction;
  const double odometry = dot(d, prior.translation());
  target = odometry;
  along = AlongSource::kOdometry;
  double off = 0.0;
  std::size_t ends = 0;
  // The ends are associated where odometry puts the view along d, not
  // where the hypothesis does: a corridor's door jambs repeat, and ends
  // matched from a hypothesis shifted along it confirm the shift.
  const core::Vec2 shift = (odometry - dot(d, pose.translation())) * d;
  const core::Pose2 at{pose.x + shift.x, pose.y + shift.y, pose.theta};
  if (params_.use_endpoints && endpoint_offset(at, d, off, ends)) {
    const double ends_information =
        static_cast<double>(ends) / (params_.endpoint_sigma_m * params_.endpoint_sigma_m);
    const double from_ends = odometry + off;
    target = (odometry_information * odometry + ends_information * from_ends) /
             (odometry_information + ends_information);
    if (ends_information >= odometry_information) along = AlongSource::kEndpoints;
  }
  pin = d;
}

core::Pose2 ModelAligner::refine_points(const core::Pose2& start, const core::Pose2& prior, bool& parallel, AlongSource& along,
                                  double& rms) {
  core::Pose2 pose = start;
  const double tol = params_.match_distance_m;
  rms = 0.0;
  if (points_ == nullptr || points_->empty()) return pose;
  for (std::size_t it = 0; it < params_.point_iterations; ++it) {
    solver_.reset(pose);
    const core::PoseTrig trig(pose);
    for (const SurfacePoint& sp : *points_) {
      const core::Vec2 q = trig.apply(sp.p);
      const core::Vec2 t = trig.rotate(sp.tangent);
      near_.clear();
      grid_.query(core::Vec2{q.x - tol, q.y - tol}, core::Vec2{q.x + tol, q.y + tol},
                  [&](std::size_t i) { near_.push_back(static_cast<std::uint32_t>(i)); });
      const Seg* best = nullptr;
      double best_d = tol;
      for (const std::uint32_t i : near_) {
        const Seg& v = model_[i];
        if (dot(t, v.u) < std::cos(params_.match_angle_rad)) continue;
        const double along_v = dot(q - v.a, v.u);
        if (along_v < -tol || along_v > v.length + tol) continue;
        const double d = std::abs(dot(v.n, q) - v.c);
        if (d <= best_d) {
          best_d = d;
          best = &v;
        }
      }
      if (best != nullptr) solver_.add(sp.p, best->n, best->c, sp.weight_m * cauchy(best_d, 0.5 * tol));
    }
    if (solver_.weight() <= 0.0) break;
    rms = std::sqrt(solver_.weighted_squared_residual() / solver_.weight());
    std::optional<core::Vec2> pin;
    double target = 0.0;
    pin_weak_direction(pose, prior, pin, target, parallel, along);
    const std::optional<core::Pose2> next = solver_.solve(pin, target);
    if (!next) break;
    const double step = norm(next->translation() - pose.translation()) + std::abs(core::wrap_angle(next->theta - pose.theta));
    pose = *next;
    if (step < 1e-6) break;
  }
  return pose;
}

core::Pose2 ModelAligner::refine(const core::Pose2& start, const core::Pose2& prior, Evaluation& out, bool& parallel,
                           AlongSource& along) {
  core::Pose2 pose = start;
  const double coarse = params_.coarse_match_distance_m;
  const double fine = params_.match_distance_m;
  const std::size_t iters = params_.refine_iterations;
  parallel = false;
  along = AlongSource::kLines;
  for (std::size_t it = 0; it < iters; ++it) {
    const double progress =
        iters > 2 ? std::min(1.0, static_cast<double>(it) / static_cast<double>(iters - 2)) : 1.0;
    const double tol = coarse * std::pow(fine / coarse, progress);
    solver_.reset(pose);
    double sq = 0.0;
    double w = 0.0;
    for (const Seg& u : local_) (void)match_segment(u, pose, tol, &solver_, sq, w);
    if (solver_.weight() <= 0.0) break;
    std::optional<core::Vec2> pin;
    double target = 0.0;
    pin_weak_direction(pose, prior, pin, target, parallel, along);
    const std::optional<core::Pose2> next = solver_.solve(pin, target);
    if (!next) break;
    const double step = norm(next->translation() - pose.translation()) + std::abs(core::wrap_angle(next->theta - pose.theta));
    pose = *next;
    if (progress >= 1.0 && step < 1e-6) break;
  }
  double sq = 0.0;
  double w = 0.0;
  out.matched = 0.0;
  for (const Seg& u : local_) out.matched += match_segment(u, pose, fine, nullptr, sq, w);
  out.rms = w > 0.0 ? std::sqrt(sq / w) : 0.0;
  return pose;
}

AlignmentResult ModelAligner::align(const LocalModel& local, const core::Pose2& prior) {
  return align(local, prior, params_.prior_translation_sigma_m);
}

AlignmentResult ModelAligner::align(const LocalModel& local, const core::Pose2& prior, double translation_sigma_m) {
  translation_sigma_m_ = translation_sigma_m > 0.0 ? translation_sigma_m : params_.prior_translation_sigma_m;
  AlignmentResult res;
  res.pose = prior;
  prepare_local(local);
  points_ = &local.points;
  res.usable_m = cumulative_.empty() ? 0.0 : cumulative_.back();
  if (local_.empty()) {
    res.reason = "no usable local segment";
    return res;
  }
  if (model_.empty()) {
    res.reason = "the layout has no solid edge";
    return res;
  }
  gather_candidates(prior);
  if (candidates_.empty()) {
    res.reason = "no layout segment within reach of the prior";
    return res;
  }
  hypotheses_.clear();
  seen_.clear();
  consider(prior, prior);
  sample_hypotheses(prior);
  res.hypotheses = hypotheses_.size();
  const std::size_t keep = std::min<std::size_t>(params_.keep_hypotheses, hypotheses_.size());
  std::partial_sort(hypotheses_.begin(), hypotheses_.begin() + static_cast<std::ptrdiff_t>(keep), hypotheses_.end(),
                    [](const Hypothesis& a, const Hypothesis& b) { return a.score > b.score; });
  bool found = false;
  Evaluation best;
  double best_score = 0.0;
  for (std::size_t k = 0; k < keep; ++k) {
    Evaluation ev;
    bool parallel = false;
    AlongSource along = AlongSource::kLines;
    const core::Pose2 p = refine(hypotheses_[k].pose, prior, ev, parallel, along);
    if (std::abs(core::wrap_angle(p.theta - prior.theta)) > params_.rotation_gate_rad ||
        norm(p.translation() - prior.translation()) > params_.translation_gate_m) {
      continue;
    }
    const double score = ev.matched - prior_penalty(p, prior);
    const bool better = !found || score > best_score + 1e-6 || (std::abs(score - best_score) <= 1e-6 && ev.rms < best.rms);
    if (!better) continue;
    found = true;
    best = ev;
    best_score = score;
    res.pose = p;
    res.parallel = parallel;
    res.along = along;
  }
  if (!found) {
    res.reason = "no hypothesis within the gates";
    return res;
  }
  if (params_.point_iterations > 0 && points_ != nullptr && !points_->empty()) {
    double point_rms = 0.0;
    bool parallel = res.parallel;
    AlongSource along = res.along;
    const core::Pose2 p = refine_points(res.pose, prior, parallel, along, point_rms);
    if (std::abs(core::wrap_angle(p.theta - prior.theta)) <= params_.rotation_gate_rad &&
        norm(p.translation() - prior.translation()) <= params_.translation_gate_m) {
      double sq = 0.0;
      double w = 0.0;
      double matched = 0.0;
      for (const Seg& u : local_) matched += match_segment(u, p, params_.match_distance_m, nullptr, sq, w);
      if (matched >= best.matched - 0.05 * res.usable_m) {
        res.pose = p;
        res.parallel = parallel;
        res.along = along;
        best.matched = matched;
        best.rms = w > 0.0 ? std::sqrt(sq / w) : 0.0;
      }
    }
  }
  res.matched_m = best.matched;
  res.quality = res.usable_m > 0.0 ? best.matched / res.usable_m : 0.0;
  res.rms_m = best.rms;
  if (res.matched_m < params_.min_matched_length_m) {
    res.reason = "matched length below min_matched_length_m";
  } else if (res.quality < params_.min_quality) {
    res.reason = "quality below min_quality";
  } else if (res.rms_m > params_.max_rms_m) {
    res.reason = "RMS residual above max_rms_m";
  } else {
    res.reliable = true;
  }
  if (!res.reliable) {
    res.pose = prior;  // what matched is too little to trust over odometry
    return res;
  }
  information_at(res.pose, res.parallel, res);
  return res;
}

void ModelAligner::information_at(const core::Pose2& pose, bool parallel, AlignmentResult& res) {
  solver_.reset(pose);
  owner_solvers_.resize(owners_.size());
  for (LinePoseSolver& o : owner_solvers_) o.reset(pose);
  double sq = 0.0;
  double w = 0.0;
  for (const Seg& u : local_) {
    (void)match_segment(u, pose, params_.match_distance_m, &solver_, sq, w, owners_.empty() ? nullptr : &owner_solvers_);
  }
  const double s2 = params_.match_distance_m * params_.match_distance_m;
  // Along a degenerate direction d: the real ends' information only.
  Eigen::Matrix3d q = Eigen::Matrix3d::Identity();
  double along = 0.0;
  Eigen::Vector2d d = Eigen::Vector2d::Zero();
  if (parallel) {
    const core::Vec2 dv = solver_.information().weak_direction;
    d = Eigen::Vector2d(dv.x, dv.y);
    q.topLeftCorner<2, 2>() = Eigen::Matrix2d::Identity() - d * d.transpose();
    double off = 0.0;
    std::size_t ends = 0;
    if (params_.use_endpoints && endpoint_offset(pose, dv, off, ends)) {
      along = static_cast<double>(ends) / (params_.endpoint_sigma_m * params_.endpoint_sigma_m);
    }
  }
  const auto project = [&](const Eigen::Matrix3d& h, double ends) {
    Eigen::Matrix3d info = q * (h / s2) * q;
    info.topLeftCorner<2, 2>() += ends * d * d.transpose();
    return info;
  };
  res.information = project(solver_.hessian(), along);
  res.information_by_owner.clear();
  std::size_t most = 0;
  for (std::size_t k = 0; k < owner_solvers_.size(); ++k) {
    if (owner_solvers_[k].weight() > owner_solvers_[most].weight()) most = k;
  }
  for (std::size_t k = 0; k < owner_solvers_.size(); ++k) {
    if (owner_solvers_[k].weight() <= 0.0) continue;
    res.information_by_owner.emplace_back(owners_[k], project(owner_solvers_[k].hessian(), k == most ? along : 0.0));
  }
}

}  // namespace nbvscout::layout
