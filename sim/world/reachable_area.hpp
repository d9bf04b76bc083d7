// ReachableArea: the ground-truth free area of a run, and the coverage
// metric of bench-explore: "the fraction of the ground-truth free area,
// reachable from the start, that lies inside F".
//
// The ground truth is the area a disc robot of the given radius can sweep
// from the start: the free space is eroded by the radius (Clipper offset,
// round joins), the connected component holding the start is kept, and it is
// dilated back by the radius and clipped to the free space (a morphological
// opening of the start's component). This and not the sensor point's
// component, because a room behind a gap narrower than the robot can be
// glimpsed but never entered or fully seen, so counting it would make the
// coverage target depend on the map's gaps rather than on the strategy; and
// the dilation keeps the band along the walls that the robot's centre never
// reaches but its sensor sees. Radius 0 gives the sensor point's component.
// Inside corners lose (1 - pi/4) r^2 each to the opening.
//
// All of it in integer millimetres (clipper_units.hpp); arcs are drawn to
// 0.25 mm. Tool-side: allocates; compute O(V log V) in the plan's vertices,
// fraction_inside O((V + W) log(V + W)) with W the polygons' vertices.
#pragma once

#include <polyclipping/clipper.hpp>

#include <cstdint>
#include <limits>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "core/vec2.hpp"
#include "sim/world/floor_plan.hpp"
#include "sim/world/geometry.hpp"

namespace nbvscout::world {

enum class PolygonFill : std::uint8_t { kEvenOdd, kNonZero };

class ReachableArea {
 public:
  // nullopt with `error` set when the disc does not fit at `start`.
  [[nodiscard]] static std::optional<ReachableArea> compute(const FloorPlan& plan, core::Vec2 start, double robot_radius_m,
                                                            std::string& error);

  [[nodiscard]] double area_m2() const noexcept { return area_m2_; }
  [[nodiscard]] const ClipperLib::Paths& region() const noexcept { return region_; }
  [[nodiscard]] std::vector<Ring> rings() const;
  [[nodiscard]] bool contains(core::Vec2 p) const noexcept;

  // Area (m^2) of the ground truth inside the union of `polygons` (metres,
  // world frame), filled under `fill`.
  [[nodiscard]] double area_inside_m2(std::span<const Ring> polygons, PolygonFill fill = PolygonFill::kEvenOdd) const;
  // area_inside_m2 / area_m2, in [0, 1].
  [[nodiscard]] double fraction_inside(std::span<const Ring> polygons, PolygonFill fill = PolygonFill::kEvenOdd) const;

 private:
  ClipperLib::Paths region_;
  double area_m2_ = 0.0;
};

// A start for a disc robot of `robot_radius_m`: the point of (nearly) largest
// clearance in the largest free component that does not touch the plan's
// bounding box (so not the outside of a building drawn on white), or in the
// largest component if all touch it. Clearance found to 1 cm by bisection
// on the erosion depth, and capped at max_clearance_m (a start farther than
// the sensor's range from every wall sees nothing): beyond the cap, a vertex
// of the erosion by max_clearance_m. nullopt when the disc fits nowhere.
[[nodiscard]] std::optional<core::Vec2> suggest_start(const FloorPlan& plan, double robot_radius_m,
                                                double max_clearance_m = std::numeric_limits<double>::infinity());

}  // namespace nbvscout::world
