// HouseExpo floor plans (JSON {"verts": [[x, y], ...], "id", "bbox", ...}:
// one closed outer contour in metres; interior walls are thin notches of it
// and diagonal walls 0.01 m staircases). The contour's inside is free space
// and its outside is obstacle. The contour is rasterised (even-odd, a cell is
// free when its centre is inside) at `resolution` so that both map sources
// reach the wall tracer as an OccupancyGrid and get the same straightening;
// at the data set's own 0.01 m the raster is exact for its lattice vertices.
//
// Tool-side code: allocates the grid, O(cells + rows * vertices).
#pragma once

#include <filesystem>
#include <optional>
#include <string>

#include "sim/world/geometry.hpp"
#include "sim/world/occupancy_grid.hpp"

namespace nbvscout::world {

// The free cells of `contour` on a grid of `resolution` metres with two cells
// of obstacle margin around its bounding box; nullopt with `error` set when
// that grid would exceed kMaxGridSide a side or kMaxGridCells (checked
// before it is allocated).
[[nodiscard]] std::optional<OccupancyGrid> rasterize_contour(const Ring& contour, double resolution,
                                                             std::string& error);

[[nodiscard]] std::optional<Ring> read_houseexpo_contour(const std::filesystem::path& path, std::string& error);

[[nodiscard]] std::optional<OccupancyGrid> load_houseexpo(const std::filesystem::path& path, double resolution,
                                                          std::string& error);

}  // namespace nbvscout::world
