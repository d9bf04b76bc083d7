// ScanFitter: one LMS scan to polylines, on a fixed memory budget.
//
// The pipeline of Gonzalez-Banos et al. (1999), section 3:
//   1. the scan's valid beams become points (cos/sin tables cached per scan
//      geometry, so a scan costs no trigonometry per beam);
//   2. the points are grouped into surface clusters (breakpoint_clusterer.hpp);
//   3. each cluster with at least min_cluster_points points is fitted by
//      split-and-merge in (u, v) space with the epsilon guarantee
//      (uv_split_fitter.hpp), then its vertices are refined by total least
//      squares where that keeps the guarantee (vertex_refiner.hpp).
// Clusters that are too short are dropped, their beams listed in
// `discarded`: a wrong polyline is worse than a dropped point.
//
// Capacity is in the type: BasicScanFitter<N> and BasicFitResult<N> hold
// every buffer for a scan of N beams inline (N = 401 for the LMS 2xx:
// about 40 KiB for the fitter, 6 KiB for a result). fit() never allocates,
// never throws, and is O(n log n) typical, O(n^2) worst case, in the beams.
#pragma once

#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <span>

#include "core/beam_point.hpp"
#include "core/point2f.hpp"
#include "core/scan.hpp"
#include "onboard/common/static_vector.hpp"
#include "onboard/fit/breakpoint_clusterer.hpp"
#include "onboard/fit/fit_params.hpp"
#include "onboard/fit/uv_split_fitter.hpp"
#include "onboard/fit/vertex_refiner.hpp"

namespace nbvscout::fit {

// A polyline covering beams first_beam..last_beam (inclusive); its vertices
// are result.vertices[vertex_begin .. vertex_begin + vertex_count).
struct Polyline {
  std::uint16_t first_beam = 0;
  std::uint16_t last_beam = 0;
  std::uint16_t vertex_begin = 0;
  std::uint16_t vertex_count = 0;
};

template <std::size_t N>
struct BasicFitResult {
  common::StaticVector<core::Point2f, N> vertices;
  common::StaticVector<Polyline, N / 2 + 1> polylines;
  common::StaticVector<std::uint16_t, N> discarded;  // valid beams left out of every polyline
  std::uint16_t valid_beams = 0;
  std::uint16_t clusters = 0;
  std::uint16_t refinements_kept = 0;      // clusters whose TLS vertices met the bound
  std::uint16_t refinements_rejected = 0;  // clusters that kept their chord vertices

  [[nodiscard]] std::span<const core::Point2f> vertices_of(const Polyline& p) const noexcept {
    return vertices.span().subspan(p.vertex_begin, p.vertex_count);
  }
  void clear() noexcept {
    vertices.clear();
    polylines.clear();
    discarded.clear();
    valid_beams = clusters = refinements_kept = refinements_rejected = 0;
  }
};

using FitResult = BasicFitResult<core::kMaxBeams>;

template <std::size_t N>
class BasicScanFitter {
 public:
  // `params` must have passed validate() (done once, at configuration).
  explicit BasicScanFitter(const FitParams& params) noexcept : params_(params) {}

  void fit(const core::BasicScan<N>& scan, BasicFitResult<N>& out) noexcept {
    out.clear();
    update_tables(scan);
    points_.clear();
    const std::size_t count = scan.count <= N ? scan.count : N;
    for (std::size_t i = 0; i < count; ++i) {
      if (!scan.valid(i)) continue;
      const double r = scan.range[i];
      (void)points_.push_back(core::BeamPoint{r * cos_[i], r * sin_[i], r, scan.bearing(i),
                                        static_cast<std::uint16_t>(i)});
    }
    out.valid_beams = static_cast<std::uint16_t>(points_.size());
    const std::span<const core::BeamPoint> all = points_.span();
    const std::size_t n_clusters =
        find_clusters(all, scan.angle_increment, params_, std::span<Cluster>(clusters_));
    out.clusters = static_cast<std::uint16_t>(n_clusters);
    // The split works to a hair under epsilon so that float storage of the
    // vertices can never push a point over the bound.
    const double epsilon = params_.epsilon_m - 1e-6;
    for (std::size_t c = 0; c < n_clusters; ++c) {
      const std::span<const core::BeamPoint> pts = all.subspan(clusters_[c].begin, clusters_[c].size());
      if (pts.size() < params_.min_cluster_points) {
        discard(pts, out);
        continue;
      }
      const std::size_t n_breaks =
          fit_breakpoints(pts, epsilon, std::span<std::uint16_t>(breaks_), std::span<IndexRange>(stack_));
      const std::span<const std::uint16_t> breaks(breaks_.data(), n_breaks);
      emit(pts, breaks, epsilon, out);
    }
  }

  // The valid points of the last scan fitted, in beam order.
  [[nodiscard]] std::span<const core::BeamPoint> points() const noexcept { return points_.span(); }
  [[nodiscard]] const FitParams& params() const noexcept { return params_; }

 private:
  void update_tables(const core::BasicScan<N>& scan) noexcept {
    if (scan.angle_min == table_min_ && scan.angle_increment == table_increment_ &&
        scan.count <= table_count_) {
      return;
    }
    for (std::size_t i = 0; i < scan.count && i < N; ++i) {
      cos_[i] = std::cos(scan.bearing(i));
      sin_[i] = std::sin(scan.bearing(i));
    }
    table_min_ = scan.angle_min;
    table_increment_ = scan.angle_increment;
    table_count_ = scan.count;
  }

  void discard(std::span<const core::BeamPoint> pts, BasicFitResult<N>& out) noexcept {
    for (const core::BeamPoint& p : pts) (void)out.discarded.push_back(p.beam);
  }

  void emit(std::span<const core::BeamPoint> pts, std::span<const std::uint16_t> breaks, double epsilon,
            BasicFitResult<N>& out) noexcept {
    if (breaks.size() < 2 || out.polylines.full() ||
        out.vertices.size() + breaks.size() > out.vertices.capacity()) {
      discard(pts, out);
      return;
    }
    const std::span<core::Point2f> refined(refined_.data(), breaks.size());
    bool use_refined = false;
    if (params_.refine_vertices) {
      use_refined = refine_vertices(pts, breaks, epsilon, refined);
      if (use_refined) {
        ++out.refinements_kept;
      } else {
        ++out.refinements_rejected;
      }
    }
    const auto begin = static_cast<std::uint16_t>(out.vertices.size());
    for (std::size_t t = 0; t < breaks.size(); ++t) {
      const core::BeamPoint& p = pts[breaks[t]];
      (void)out.vertices.push_back(use_refined ? refined[t]
                                               : core::Point2f{static_cast<float>(p.x), static_cast<float>(p.y)});
    }
    (void)out.polylines.push_back(Polyline{pts.front().beam, pts.back().beam, begin,
                                           static_cast<std::uint16_t>(breaks.size())});
  }

  FitParams params_;
  common::StaticVector<core::BeamPoint, N> points_;
  std::array<Cluster, N> clusters_{};
  std::array<std::uint16_t, N> breaks_{};
  std::array<IndexRange, N> stack_{};
  std::array<core::Point2f, N> refined_{};
  std::array<double, N> cos_{};
  std::array<double, N> sin_{};
  float table_min_ = std::nanf("");
  float table_increment_ = std::nanf("");
  std::uint16_t table_count_ = 0;
};

using ScanFitter = BasicScanFitter<core::kMaxBeams>;

}  // namespace nbvscout::fit
