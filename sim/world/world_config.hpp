// The world simulator's configuration (config/world.yaml): the laser model,
// the robot disc and its sensor mount, and the map-reading parameters, read
// once and validated before any run. Every key is required, so a config file
// always states every unit; an error names the key.
//
// Tool-side: yaml-cpp parses and allocates; O(file size).
#pragma once

#include <filesystem>
#include <optional>
#include <string>

#include "core/pose2.hpp"
#include "sim/world/floor_plan.hpp"
#include "sim/world/geometry.hpp"
#include "sim/world/laser_params.hpp"

namespace nbvscout::world {

struct WorldConfig {
  LaserParams laser;
  double robot_radius_m = 0.25;
  core::Pose2 sensor_mount;  // robot frame
  MapLoadParams map;
};

[[nodiscard]] std::optional<WorldConfig> load_world_config(const std::filesystem::path& path, std::string& error);

}  // namespace nbvscout::world
