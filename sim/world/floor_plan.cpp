#include "sim/world/floor_plan.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "sim/world/clipper_units.hpp"
#include "sim/world/houseexpo_map.hpp"
#include "sim/world/ros_map.hpp"

namespace nbvscout::world {

FloorPlan FloorPlan::from_rings(std::span<const Ring> rings, std::string name, double index_cell_m) {
  FloorPlan plan;
  plan.name_ = std::move(name);
  ClipperLib::Clipper clipper;
  clipper.AddPaths(to_clipper(rings), ClipperLib::ptSubject, true);
  clipper.Execute(ClipperLib::ctUnion, plan.free_mm_, ClipperLib::pftEvenOdd, ClipperLib::pftEvenOdd);
  plan.free_area_m2_ = area_m2(plan.free_mm_);
  plan.raster_free_area_m2_ = std::numeric_limits<double>::quiet_NaN();
  std::vector<Segment> walls;
  plan.lo_ = {std::numeric_limits<double>::max(), std::numeric_limits<double>::max()};
  plan.hi_ = {std::numeric_limits<double>::lowest(), std::numeric_limits<double>::lowest()};
  for (const ClipperLib::Path& path : plan.free_mm_) {
    Ring ring = from_clipper(path);
    for (std::size_t i = 0; i < ring.size(); ++i) {
      walls.push_back({ring[i], ring[(i + 1) % ring.size()]});
      plan.lo_ = {std::min(plan.lo_.x, ring[i].x), std::min(plan.lo_.y, ring[i].y)};
      plan.hi_ = {std::max(plan.hi_.x, ring[i].x), std::max(plan.hi_.y, ring[i].y)};
    }
    plan.rings_.push_back(std::move(ring));
  }
  if (walls.empty()) plan.lo_ = plan.hi_ = {0.0, 0.0};
  plan.index_ = SegmentGrid(walls, index_cell_m);
  return plan;
}

std::optional<FloorPlan> FloorPlan::from_grid(const OccupancyGrid& grid, std::string name,
                                              const MapLoadParams& params, std::string& error) {
  const auto rings = trace_walls(grid, params.trace, error);
  if (!rings) return std::nullopt;
  FloorPlan plan = from_rings(*rings, std::move(name), params.index_cell_m);
  plan.raster_free_area_m2_ =
      static_cast<double>(grid.count(Cell::kFree)) * grid.resolution() * grid.resolution();
  if (plan.wall_count() == 0) {
    error = plan.name_ + ": the map has no free space";
    return std::nullopt;
  }
  return plan;
}

std::optional<FloorPlan> FloorPlan::load(const std::filesystem::path& path, const MapLoadParams& params,
                                         std::string& error) {
  const std::string ext = path.extension().string();
  std::optional<OccupancyGrid> grid;
  if (ext == ".yaml" || ext == ".yml") {
    grid = load_ros_map(path, error);
  } else if (ext == ".json") {
    grid = load_houseexpo(path, params.houseexpo_resolution_m, error);
  } else {
    error = path.string() + ": unknown map type (expected .yaml/.yml map_server or .json HouseExpo)";
    return std::nullopt;
  }
  if (!grid) return std::nullopt;
  return from_grid(*grid, path.stem().string(), params, error);
}

bool FloorPlan::is_free(core::Vec2 p) const noexcept {
  const ClipperLib::IntPoint q(to_clipper_units(p.x), to_clipper_units(p.y));
  int inside = 0;
  for (const ClipperLib::Path& path : free_mm_) {
    const int r = ClipperLib::PointInPolygon(q, path);
    if (r < 0) return false;  // on a wall
    inside += r;
  }
  return inside % 2 == 1;
}

}  // namespace nbvscout::world
