// The world simulator's configuration (config/world.yaml): the laser model,
// the robot disc and its sensor mount, and the map-reading parameters, read
// once and validated before any run. Every key is required, so a config file
// always states every unit; an error names the key. The keys, units, ranges
// and docs are one field table (yaml_config/field_table.hpp).
//
// Tool-side: yaml-cpp parses and allocates; O(file size).
#pragma once

#include <filesystem>
#include <initializer_list>
#include <iosfwd>
#include <optional>
#include <string>
#include <string_view>

#include "core/pose2.hpp"
#include "sim/world/floor_plan.hpp"
#include "sim/world/geometry.hpp"
#include "sim/world/laser_params.hpp"
#include "yaml_config/origins.hpp"

namespace YAML {
class Node;
}

namespace nbvscout::world {

struct WorldConfig {
  LaserParams laser;
  double robot_radius_m = 0.25;
  core::Pose2 sensor_mount;  // robot frame
  MapLoadParams map;
};

[[nodiscard]] std::optional<WorldConfig> load_world_config(const std::filesystem::path& path, std::string& error);
// The same from a composed document whose other top-level keys are `extra`
// (config/sim.yaml's own sections); "" or the error (no file name).
[[nodiscard]] std::string parse_world_config(const YAML::Node& root, WorldConfig& c,
                                             std::initializer_list<std::string_view> extra);
// Every field, one line each with its unit and the file it came from.
void print_world_config(std::ostream& out, const WorldConfig& c, const yaml_config::Origins& origins);

}  // namespace nbvscout::world
