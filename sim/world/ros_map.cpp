#include "sim/world/ros_map.hpp"

#include <yaml-cpp/yaml.h>

#include <cmath>

#include "sim/world/map_file.hpp"

namespace nbvscout::world {

namespace {

// Beyond these the map's millimetre geometry (Clipper integers, the ray
// caster's doubles) loses the walls: 0.1 mm to 100 m a pixel, and an origin
// within 1000 km, with at most 65535 pixels a side, keep every coordinate
// within 7.6e6 m.
constexpr double kMinResolutionM = 1e-4;
constexpr double kMaxResolutionM = 100.0;
constexpr double kMaxOriginM = 1e6;

template <typename T>
bool get(const YAML::Node& doc, const char* key, T& out, const std::filesystem::path& path, std::string& error) {
  const YAML::Node node = doc[key];
  if (!node) {
    error = path.string() + ": missing field '" + key + "'";
    return false;
  }
  try {
    out = node.as<T>();
  } catch (const YAML::Exception& e) {
    error = path.string() + ": field '" + key + "' is malformed: " + e.what();
    return false;
  }
  return true;
}

}  // namespace

std::optional<RosMapInfo> read_ros_map_yaml(const std::filesystem::path& yaml_path, std::string& error) {
  const std::optional<std::string> text = read_map_file(yaml_path, "map", error);
  if (!text) return std::nullopt;
  YAML::Node doc;
  try {
    doc = YAML::Load(*text);
  } catch (const YAML::Exception& e) {
    error = yaml_path.string() + ": " + e.what();
    return std::nullopt;
  }
  if (!doc.IsMap()) {
    error = yaml_path.string() + ": not a YAML mapping";
    return std::nullopt;
  }
  RosMapInfo info;
  std::string image;
  std::vector<double> origin;
  int negate = 0;
  if (!get(doc, "image", image, yaml_path, error) || !get(doc, "resolution", info.resolution, yaml_path, error) ||
      !get(doc, "origin", origin, yaml_path, error) || !get(doc, "negate", negate, yaml_path, error) ||
      !get(doc, "occupied_thresh", info.occupied_thresh, yaml_path, error) ||
      !get(doc, "free_thresh", info.free_thresh, yaml_path, error)) {
    return std::nullopt;
  }
  if (origin.size() != 3 || !(std::abs(origin[0]) <= kMaxOriginM) || !(std::abs(origin[1]) <= kMaxOriginM) ||
      !std::isfinite(origin[2])) {
    error = yaml_path.string() + ": field 'origin' must be [x, y, yaw] (metres, metres, radians), x and y within 1e6 m";
    return std::nullopt;
  }
  if (!(info.resolution >= kMinResolutionM && info.resolution <= kMaxResolutionM)) {
    error = yaml_path.string() + ": field 'resolution' must be in [0.0001, 100] metres per pixel";
    return std::nullopt;
  }
  if (!(info.free_thresh >= 0.0 && info.free_thresh <= info.occupied_thresh && info.occupied_thresh <= 1.0)) {
    error = yaml_path.string() + ": thresholds must satisfy 0 <= free_thresh <= occupied_thresh <= 1";
    return std::nullopt;
  }
  if (doc["mode"]) {
    std::string mode;
    if (!get(doc, "mode", mode, yaml_path, error)) return std::nullopt;
    if (mode == "trinary") {
      info.mode = MapMode::kTrinary;
    } else if (mode == "scale") {
      info.mode = MapMode::kScale;
    } else if (mode == "raw") {
      info.mode = MapMode::kRaw;
    } else {
      error = yaml_path.string() + ": field 'mode' must be trinary, scale or raw, not '" + mode + "'";
      return std::nullopt;
    }
  }
  info.negate = negate != 0;
  info.origin = core::Pose2{origin[0], origin[1], origin[2]};
  const std::filesystem::path image_path(image);
  info.image = image_path.is_absolute() ? image_path : yaml_path.parent_path() / image_path;
  return info;
}

OccupancyGrid grid_from_image(const Image& image, const RosMapInfo& info) {
  OccupancyGrid grid(image.width, image.height, info.resolution, info.origin);
  const bool has_alpha = image.channels == 2 || image.channels == 4;
  const int averaged = info.mode == MapMode::kTrinary || !has_alpha ? image.channels : image.channels - 1;
  for (int row = 0; row < image.height; ++row) {
    const int iy = image.height - 1 - row;
    for (int x = 0; x < image.width; ++x) {
      int sum = 0;
      for (int c = 0; c < averaged; ++c) sum += image.at(x, row, c);
      double v = static_cast<double>(sum) / static_cast<double>(averaged);
      if (info.negate) v = 255.0 - v;
      Cell cell = Cell::kUnknown;
      if (info.mode == MapMode::kRaw) {
        if (v == 0.0) cell = Cell::kFree;
        if (v == 100.0) cell = Cell::kOccupied;
      } else {
        const double p = (255.0 - v) / 255.0;
        if (p > info.occupied_thresh) {
          cell = Cell::kOccupied;
        } else if (p < info.free_thresh) {
          cell = Cell::kFree;
        }
      }
      grid.set(x, iy, cell);
    }
  }
  return grid;
}

std::optional<OccupancyGrid> load_ros_map(const std::filesystem::path& yaml_path, std::string& error) {
  const auto info = read_ros_map_yaml(yaml_path, error);
  if (!info) return std::nullopt;
  const auto image = read_image(info->image, error);
  if (!image) return std::nullopt;
  return grid_from_image(*image, *info);
}

}  // namespace nbvscout::world
