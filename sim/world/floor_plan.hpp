// FloorPlan: the simulated building, as the closed boundary rings of its
// free space and the wall segments they are made of, with the spatial index
// every query runs on.
//
// The free space is the even-odd fill of the traced rings, normalised by a
// Clipper union in integer millimetres (outer boundaries counter-clockwise,
// holes clockwise, no self-intersections); the walls are the edges of exactly
// that region, so the ray caster, the collision checker and the ground-truth
// area all see one geometry. Maps come from ROS map_server YAML (+ PNG/PGM)
// or HouseExpo JSON, chosen by the file's extension, or from rings given
// directly (tests, generated worlds).
//
// Tool-side: building allocates (rings, segments, index); afterwards every
// query is const. Memory: 16 bytes per ring vertex twice (metres and
// millimetres) plus the SegmentGrid. The index holds a copy of the walls, so
// the plan may be moved, but components holding a reference to index()
// (SimulatedLaser, DiffDriveRobot) must not outlive it.
#pragma once

#include <polyclipping/clipper.hpp>

#include <filesystem>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "core/vec2.hpp"
#include "sim/world/geometry.hpp"
#include "sim/world/occupancy_grid.hpp"
#include "sim/world/segment_grid.hpp"
#include "sim/world/wall_tracer.hpp"

namespace nbvscout::world {

struct MapLoadParams {
  double houseexpo_resolution_m = 0.01;  // raster step for HouseExpo contours
  double index_cell_m = 0.5;             // SegmentGrid cell edge
  TraceParams trace;
};

class FloorPlan {
 public:
  FloorPlan() = default;

  // The free space is the even-odd fill of `rings` (metres, world frame).
  [[nodiscard]] static FloorPlan from_rings(std::span<const Ring> rings, std::string name,
                                            double index_cell_m = MapLoadParams{}.index_cell_m);
  [[nodiscard]] static std::optional<FloorPlan> from_grid(const OccupancyGrid& grid, std::string name,
                                                          const MapLoadParams& params, std::string& error);
  // *.yaml / *.yml: ROS map_server; *.json: HouseExpo.
  [[nodiscard]] static std::optional<FloorPlan> load(const std::filesystem::path& path, const MapLoadParams& params,
                                                     std::string& error);

  [[nodiscard]] const std::string& name() const noexcept { return name_; }
  // Boundary rings of the free space: outer boundaries counter-clockwise,
  // holes (obstacles inside a free region) clockwise.
  [[nodiscard]] std::span<const Ring> rings() const noexcept { return rings_; }
  [[nodiscard]] std::span<const Segment> walls() const noexcept { return index_.segments(); }
  [[nodiscard]] std::size_t wall_count() const noexcept { return index_.segments().size(); }
  [[nodiscard]] const SegmentGrid& index() const noexcept { return index_; }
  // The free region in Clipper millimetres (clipper_units.hpp), as rings().
  [[nodiscard]] const ClipperLib::Paths& free_region() const noexcept { return free_mm_; }
  [[nodiscard]] double free_area_m2() const noexcept { return free_area_m2_; }
  // Free cells times the cell area of the grid the plan was traced from
  // (NaN for plans built from rings): the raster's own figure, for checks.
  [[nodiscard]] double raster_free_area_m2() const noexcept { return raster_free_area_m2_; }
  [[nodiscard]] core::Vec2 min_corner() const noexcept { return lo_; }
  [[nodiscard]] core::Vec2 max_corner() const noexcept { return hi_; }
  // Strictly inside the free space. O(vertices).
  [[nodiscard]] bool is_free(core::Vec2 p) const noexcept;

 private:
  std::string name_;
  std::vector<Ring> rings_;
  ClipperLib::Paths free_mm_;
  double free_area_m2_ = 0.0;
  double raster_free_area_m2_ = 0.0;
  core::Vec2 lo_;
  core::Vec2 hi_;
  SegmentGrid index_;
};

}  // namespace nbvscout::world
