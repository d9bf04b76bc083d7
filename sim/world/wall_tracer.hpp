// Wall tracing: the boundary between free and not-free cells of an
// OccupancyGrid (occupied and unknown cells, and everything outside the grid,
// are obstacle) as closed polygons in the world frame.
//
// Potrace (Selinger 2003, libpotrace) does the vectorisation: it decomposes
// the obstacle bitmap into boundary paths on the pixel-corner lattice, finds
// for each the polygon with the fewest segments whose edges stay within half
// a pixel of the path, and places each vertex by least squares. Diagonal
// walls so come out as single straight segments with their true direction
// (hence correct normals for the incidence model) instead of pixel
// staircases, and a one-pixel wall keeps its thickness. Only the polygon
// stage is used (alphamax 0: every vertex a corner, no Bezier curves).
// Ambiguous diagonal pixel pairs join obstacles (turn policy "black"), so a
// wall drawn as an 8-connected diagonal line stays closed to the free space.
// The traced polygon lies within about half a cell of the raster boundary.
//
// Tool-side code: allocates the bitmap (one bit per cell) and the rings;
// O(cells + boundary length^2) worst case, milliseconds for the maps here.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "sim/world/geometry.hpp"
#include "sim/world/occupancy_grid.hpp"

namespace nbvscout::world {

struct TraceParams {
  // Obstacle or free blobs of at most this many cells are dropped (potrace's
  // turdsize); 0 keeps every cell.
  int despeckle_cells = 0;
};

// Every boundary ring: outer boundaries of free regions, obstacles inside
// them, free pockets inside those, and so on; their even-odd fill is the free
// space. nullopt with `error` set if the grid is empty or potrace fails.
[[nodiscard]] std::optional<std::vector<Ring>> trace_walls(const OccupancyGrid& grid, const TraceParams& params,
                                                           std::string& error);

}  // namespace nbvscout::world
