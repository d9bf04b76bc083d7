// ROS map_server maps: a YAML file (image, resolution, origin, negate,
// occupied_thresh, free_thresh, optional mode) and its PNG or PGM bitmap,
// read into an OccupancyGrid with the map_server (ROS 1) rules:
//   - the channels of a pixel are averaged (alpha too in trinary mode, as
//     map_server does), negate replaces the average v by 255 - v;
//   - darkness p = (255 - v) / 255; occupied when p > occupied_thresh, free
//     when p < free_thresh, unknown otherwise (trinary and scale modes);
//     raw mode: v == 0 free, v == 100 occupied, anything else unknown;
//   - image row 0 is the top of the map, `origin` [x, y, yaw] is the pose of
//     the lower-left pixel's lower-left corner (metres, radians); the image
//     path is relative to the YAML file's folder.
// Every field map_server requires is required here; a missing or malformed
// one is an error naming the field. A resolution outside [0.0001, 100] m per
// pixel, or an origin beyond 1e6 m, is an error too (the geometry would not
// survive it), and so is a file that is not a regular file.
//
// Tool-side code: allocates the image and the grid, O(pixels).
#pragma once

#include <filesystem>
#include <optional>
#include <string>

#include "sim/world/image_file.hpp"
#include "sim/world/occupancy_grid.hpp"

namespace nbvscout::world {

enum class MapMode : std::uint8_t { kTrinary, kScale, kRaw };

struct RosMapInfo {
  std::filesystem::path image;  // resolved against the YAML file's folder
  double resolution = 0.0;      // metres per pixel
  core::Pose2 origin;                 // metres, radians
  bool negate = false;
  double occupied_thresh = 0.65;
  double free_thresh = 0.196;
  MapMode mode = MapMode::kTrinary;
};

[[nodiscard]] std::optional<RosMapInfo> read_ros_map_yaml(const std::filesystem::path& yaml_path, std::string& error);

// The grid of `image` under the thresholds of `info`.
[[nodiscard]] OccupancyGrid grid_from_image(const Image& image, const RosMapInfo& info);

// read_ros_map_yaml + read_image + grid_from_image.
[[nodiscard]] std::optional<OccupancyGrid> load_ros_map(const std::filesystem::path& yaml_path, std::string& error);

}  // namespace nbvscout::world
