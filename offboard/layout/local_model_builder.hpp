// LocalModelBuilder: one scan and its fitted polylines to the local model
// m = (p, f) of Gonzalez-Banos et al. (1999), section 3.
//
// The safe region f is star-shaped around the sensor, so it is built as a
// radial profile rho(beta) over the field of view:
//   * Solid pieces: the part of each polyline segment within [r, R] and at
//     incidence <= eta. For a line at distance h from the sensor whose foot
//     is at parameter 0, the incidence at parameter s is atan(|s| / h), so the
//     piece is the segment cut to |s| <= min(h tan eta, sqrt(R^2 - h^2)) and
//     |s| >= sqrt(r^2 - h^2). Segments facing away are never solid.
//   * Where a piece is the nearest surface along the ray, rho is its range
//     and the boundary is solid.
//   * Elsewhere (occlusions, no return, grazing or out-of-range surfaces,
//     discarded readings) no surface was reliably seen, and an unseen surface
//     could only cross the gap at incidence > eta, i.e. with
//     |d ln rho / d beta| > tan eta. Such a curve entering past a seen point
//     (r_j, theta_j) stays beyond the logarithmic spiral
//     r_j exp(tan eta |beta - theta_j|), so
//       rho(beta) = min(R, min_j r_j exp(tan eta |beta - theta_j|))
//     over the seen points j (valid readings and piece ends), except that
//     within one beam spacing d of theta_j the bound is flat, r_j: a surface
//     that is seen nowhere may still pass between two beams, so the spiral
//     starts at theta_j +- d, the next beam that saw nothing nearer:
//       rho(beta) = min(R, min_j r_j exp(tan eta max(0, |beta - theta_j| - d))).
//     A ray seen free out to R (a reading at or beyond R, the ends of a run
//     of beams that saw no object within range, taken at R) or to a solid
//     piece's end cannot be crossed nearer, so the min runs only over seen
//     points between beta and the nearest such ray on either side (that
//     ray's own point included): a door jamb 0.5 m away would otherwise cut
//     the view through the door, seen out to R, down to a wedge. Readings
//     nearer than R off the pieces (grazing surfaces, small objects) do not
//     stop the spirals: the paper's sensor does not see them reliably.
//     Without the flat top, the occluding end of a wall lets f cut across
//     the wall's corner between two beams (tests/offboard/layout ground truth). This is the
//     free curve: spirals, arcs at R, and, where it meets a farther piece,
//     an occlusion edge along the ray. Surfaces seen at grazing angles bound
//     rho through their readings but never enlarge f.
//   * With r > 0 the region is the annulus sector between r and rho (so the
//     disc around each sensing position stays out of F); with r = 0 the
//     sensor itself is a vertex and the field-of-view rays are free edges.
//     A field-of-view edge beam that saw nothing (no return, or a grazing
//     one dropped) says nothing about its ray: a wall may cross it at any
//     range and run into the fov at more than eta, seen by no beam. So such
//     an edge is a spiral source at max(r, clear_radius_m), the robot's own
//     footprint around the laser; a 360 deg view's other scans see there.
//   * A beam that returned beyond R (+inf, core/scan.hpp) is free up to R:
//     no spiral source, a field-of-view edge that bounds nothing, a
//     neighbour at range R for the real-end and small-object tests below,
//     and it counts with the valid beams towards min_valid_beams (a scan in
//     a room wider than 2R still says the room's middle is free).
// The lower envelope of spirals is computed in ln rho by one forward and one
// backward sweep. Free curves are polygonised with the beam bearings and at
// most free_curve_step_rad between vertices.
//
// A 360 deg view (the paper's four scans 90 deg apart at one position) is
// best built as one local model, build_view(): every scan's readings, piece
// ends and pieces are carried into the view frame (the first scan's) and one
// profile runs round the full circle, its spirals wrapping at +-pi (a scan's
// solid pieces are kept only where it is the scan looking most nearly
// straight ahead, so overlapping fits do not alternate). Then no
// scan's field-of-view edge bounds f -- another scan looks along it -- and
// only the union of what the view saw is merged. The scans must share the
// sensor's position (they turn in place) and their fields of view must cover
// the circle, each edge strictly inside another scan's field of view; r must
// be 0 (f would be an annulus, a ring with a hole). build_view() says false
// otherwise, and the caller builds the scans one by one.
//
// Small objects are runs of readings no wider than small_object_max_size_m
// whose valid neighbours are farther by small_object_min_depth_m: they are
// the apexes of narrow inward spikes of f. Their polylines are kept in p but
// flagged, never solid, and their readings still bound f.
//
// p also says which polyline ends are real ends of a surface: the next valid
// beam beyond is farther by real_end_jump_m (or there is none; a beam that
// returned beyond R counts as one at R, so a wall that leaves the range
// circle is no real end), the end is
// seen at incidence <= eta, the surface going straight on would have been
// seen on the next beam (within eta and R: an end at the incidence limit,
// where beams return nothing, is no real end), and beams there are at most
// real_end_max_spacing_m apart along the surface (r dphi / cos incidence),
// half of which is kept as the end's uncertainty. The readings on polylines
// are kept with their segment's direction, for the alignment's last step.
// Polylines are trusted as the fitter made them (vertices in increasing
// bearing); the field of view is centred on the sensor's x axis.
//
// Memory: vectors sized by the scan (the view), reused between calls (no
// allocation in steady state beyond the output's vectors). Complexity of
// build() and build_view(): O((n + s) log(n + s)) for n beams and s polyline
// segments in all (the sort of bearings), plus O(n * s) worst case to find
// the nearest piece of each profile interval.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "core/pose2.hpp"
#include "core/scan.hpp"
#include "core/vec2.hpp"
#include "offboard/layout/layout_params.hpp"
#include "offboard/layout/local_model.hpp"
#include "onboard/fit/scan_fitter.hpp"

namespace nbvscout::layout {

class LocalModelBuilder {
 public:
  // Parameters must have passed validate().
  LocalModelBuilder(const SensingModel& sensing, const LocalModelParams& params);

  void build(const core::Scan& scan, const fit::FitResult& fit, LocalModel& out);

  // One local model, in the frame of scans[0], from the scans of a view
  // taken at `poses[k]` (scan k's sensor pose in that frame). False, with
  // `out` emptied, when the scans do not make a full view (see above).
  [[nodiscard]] bool build_view(std::span<const core::Scan* const> scans, std::span<const fit::FitResult* const> fits,
                                std::span<const core::Pose2> poses, LocalModel& out);

 private:
  struct Piece {
    core::Vec2 p0;
    core::Vec2 p1;
    double t0 = 0.0;  // bearing of p0 (rad)
    double t1 = 0.0;  // bearing of p1 (rad), > t0
  };
  struct Source {
    double bearing = 0.0;
    double log_range = 0.0;
    bool seen_ray = false;  // its ray was seen free up to it: spirals from behind it stop there
  };

  // The beams of `scan` inside the field of view, [first, last]; false if fewer than two.
  [[nodiscard]] bool window(const core::Scan& scan, std::size_t& first, std::size_t& last) const;
  void add_scan_sources(const core::Scan& scan, std::size_t first, std::size_t last, double rotation);
  void find_small_objects(const core::Scan& scan, std::size_t first, std::size_t last, LocalModel& out);
  // Segments of p and points for beams [first, last]; solid pieces only within bearings [lo, hi].
  void add_segments(const core::Scan& scan, const fit::FitResult& fit, std::size_t first, std::size_t last, double lo, double hi,
                    LocalModel& out);
  void add_pieces(core::Vec2 a, core::Vec2 b, double lo, double hi);
  void profile(double lo, double hi, bool full_circle, LocalModel& out);
  [[nodiscard]] bool real_end(const core::Scan& scan, std::size_t beam, int step, std::size_t first,
                              std::size_t last, core::Vec2 end, core::Vec2 along, double& half_gap) const;

  SensingModel sensing_;
  LocalModelParams params_;
  double flat_rad_ = 0.0;  // beam spacing: the flat top of each spiral
  std::vector<Piece> pieces_;
  std::vector<Source> sources_;
  std::vector<double> bearings_;
  std::vector<double> gap_;
  std::vector<int> owner_;
  std::vector<std::uint8_t> small_beam_;
  std::vector<EdgeLabel> incoming_;
};

}  // namespace nbvscout::layout
