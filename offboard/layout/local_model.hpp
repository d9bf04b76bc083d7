// LocalModel: what one sensing position contributes, m = (p, f) in the paper,
// in the sensor frame (REP-103, metres).
//   p: every fitted polyline segment, ordered by increasing bearing so that
//      free space is on its left, with flags saying whether each end is a
//      real end of the surface (used by alignment in the parallel case);
//   f: the safe region, one counter-clockwise ring whose edges are labelled
//      solid (parts of polylines seen within [r, R] at incidence <= eta) or
//      free (arcs at R and r, occlusion rays, spirals beyond which a surface
//      would be seen at more than eta, the field-of-view rays);
//   points: the readings on those polylines, for alignment;
//   small objects: the apexes of the narrow inward spikes of f (chair legs,
//      tripods), kept apart from the layout.
//
// Memory: O(beams) vectors. It is a plain value; LocalModelBuilder fills it.
#pragma once

#include <cstdint>
#include <vector>

#include "core/vec2.hpp"

namespace nbvscout::layout {

enum class EdgeLabel : std::uint8_t { kFree = 0, kSolid = 1 };

struct LocalSegment {
  core::Vec2 a;
  core::Vec2 b;
  std::uint16_t polyline = 0;  // index in the fit result
  bool a_real_end = false;     // a is the first vertex of its polyline and a real surface end
  bool b_real_end = false;
  // At a real end, half the beam spacing along the surface there: the surface
  // ends between the vertex and this far beyond it (m).
  double a_half_gap_m = 0.0;
  double b_half_gap_m = 0.0;
  bool small_object = false;   // belongs to a small object: not part of the layout
};

// A reading that belongs to a polyline (not to a small object), with the
// direction of its polyline segment: the points the alignment's final,
// point-to-line refinement uses.
struct SurfacePoint {
  core::Vec2 p;
  core::Vec2 tangent;         // unit, in increasing bearing
  double weight_m = 0;  // the surface length it stands for: half the distance to its neighbours
};

struct SmallObject {
  core::Vec2 centre;          // metres, in the frame of the model holding it
  double radius_m = 0.0;
  std::uint32_t sightings = 1;
};

struct LocalModel {
  double stamp_s = 0.0;
  std::vector<LocalSegment> segments;
  std::vector<SurfacePoint> points;
  std::vector<core::Vec2> region;         // f, counter-clockwise, not closed (last != first)
  std::vector<EdgeLabel> labels;    // labels[i]: edge region[i] -> region[(i + 1) % n]
  std::vector<SmallObject> small_objects;
  std::uint16_t valid_beams = 0;

  [[nodiscard]] bool empty() const noexcept { return region.size() < 3; }
};

}  // namespace nbvscout::layout
