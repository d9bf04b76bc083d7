#include "sim/world/houseexpo_map.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>

#include "sim/world/map_file.hpp"

namespace nbvscout::world {

std::optional<OccupancyGrid> rasterize_contour(const Ring& contour, double resolution, std::string& error) {
  if (!(resolution > 0.0) || !std::isfinite(resolution) || contour.empty()) {
    error = "HouseExpo raster resolution must be positive metres and the contour not empty";
    return std::nullopt;
  }
  core::Vec2 lo{contour.front()};
  core::Vec2 hi{contour.front()};
  for (const core::Vec2& p : contour) {
    lo = {std::min(lo.x, p.x), std::min(lo.y, p.y)};
    hi = {std::max(hi.x, p.x), std::max(hi.y, p.y)};
  }
  constexpr int kMargin = 2;
  const core::Pose2 origin{(std::floor(lo.x / resolution) - kMargin) * resolution,
                     (std::floor(lo.y / resolution) - kMargin) * resolution, 0.0};
  // The size in doubles first: a contour far out (1e308) makes them inf,
  // which no int holds, and a large one more cells than memory does.
  const double columns = std::ceil((hi.x - origin.x) / resolution) + kMargin;
  const double rows = std::ceil((hi.y - origin.y) / resolution) + kMargin;
  if (!(columns <= kMaxGridSide && rows <= kMaxGridSide && columns * rows <= static_cast<double>(kMaxGridCells))) {
    std::array<char, 256> text{};
    std::snprintf(text.data(), text.size(),
                  "the contour spans %.6g x %.6g m: at %g m that is %.6g x %.6g cells, over the limit of %d a side "
                  "and %zu cells",
                  hi.x - lo.x, hi.y - lo.y, resolution, columns, rows, kMaxGridSide, kMaxGridCells);
    error = text.data();
    return std::nullopt;
  }
  const int width = static_cast<int>(columns);
  const int height = static_cast<int>(rows);
  OccupancyGrid grid(width, height, resolution, origin);
  std::vector<double> crossings;
  const std::size_t n = contour.size();
  for (int iy = 0; iy < height; ++iy) {
    for (int ix = 0; ix < width; ++ix) grid.set(ix, iy, Cell::kOccupied);
    const double y = origin.y + (iy + 0.5) * resolution;
    crossings.clear();
    for (std::size_t i = 0; i < n; ++i) {
      const core::Vec2 a = contour[i];
      const core::Vec2 b = contour[(i + 1) % n];
      if ((a.y > y) != (b.y > y)) crossings.push_back(a.x + (y - a.y) * (b.x - a.x) / (b.y - a.y));
    }
    std::sort(crossings.begin(), crossings.end());
    for (std::size_t k = 0; k + 1 < crossings.size(); k += 2) {
      // Cells whose centre x lies in [crossings[k], crossings[k + 1]).
      const int first = static_cast<int>(std::ceil((crossings[k] - origin.x) / resolution - 0.5));
      const int last = static_cast<int>(std::ceil((crossings[k + 1] - origin.x) / resolution - 0.5)) - 1;
      for (int ix = std::max(first, 0); ix <= std::min(last, width - 1); ++ix) grid.set(ix, iy, Cell::kFree);
    }
  }
  return grid;
}

std::optional<Ring> read_houseexpo_contour(const std::filesystem::path& path, std::string& error) {
  const std::optional<std::string> text = read_map_file(path, "HouseExpo file", error);
  if (!text) return std::nullopt;
  const nlohmann::json doc = nlohmann::json::parse(*text, nullptr, false);
  if (doc.is_discarded() || !doc.is_object()) {
    error = path.string() + ": not a JSON object";
    return std::nullopt;
  }
  const auto verts = doc.find("verts");
  if (verts == doc.end() || !verts->is_array() || verts->size() < 3) {
    error = path.string() + ": 'verts' must be an array of at least 3 [x, y] points";
    return std::nullopt;
  }
  Ring contour;
  contour.reserve(verts->size());
  for (std::size_t i = 0; i < verts->size(); ++i) {
    const auto& v = (*verts)[i];
    if (!v.is_array() || v.size() != 2 || !v[0].is_number() || !v[1].is_number()) {
      error = path.string() + ": verts[" + std::to_string(i) + "] is not an [x, y] pair of numbers";
      return std::nullopt;
    }
    contour.push_back({v[0].get<double>(), v[1].get<double>()});
    if (!std::isfinite(contour.back().x) || !std::isfinite(contour.back().y)) {
      error = path.string() + ": verts[" + std::to_string(i) + "] is not finite";
      return std::nullopt;
    }
  }
  if (std::abs(signed_area(contour)) <= 0.0) {
    error = path.string() + ": 'verts' encloses no area";
    return std::nullopt;
  }
  return contour;
}

std::optional<OccupancyGrid> load_houseexpo(const std::filesystem::path& path, double resolution,
                                            std::string& error) {
  if (!(resolution > 0.0)) {
    error = "HouseExpo raster resolution must be positive metres";
    return std::nullopt;
  }
  const auto contour = read_houseexpo_contour(path, error);
  if (!contour) return std::nullopt;
  auto grid = rasterize_contour(*contour, resolution, error);
  if (!grid) error = path.string() + ": " + error;
  return grid;
}

}  // namespace nbvscout::world
