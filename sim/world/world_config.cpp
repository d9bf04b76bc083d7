#include "sim/world/world_config.hpp"

#include <yaml-cpp/yaml.h>

#include <cmath>

#include "yaml_config/compose.hpp"

namespace nbvscout::world {

namespace {

class Reader {
 public:
  Reader(const YAML::Node& root, const std::filesystem::path& path, std::string& error)
      : root_(root), path_(path), error_(error) {}

  template <typename T>
  bool get(const char* section, const char* key, T& out) {
    return get_node(root_[section], std::string(section) + "." + key, key, out);
  }
  // `key`, or `alias` (the name config/sensing.yaml gives it); not both.
  template <typename T>
  bool get_either(const char* section, const char* key, const char* alias, T& out) {
    const YAML::Node parent = root_[section];
    if (parent && parent.IsMap() && parent[alias]) {
      if (parent[key]) {
        error_ = path_.string() + ": " + section + "." + key + ": given twice (also as " + alias + ")";
        return false;
      }
      return get_node(parent, std::string(section) + "." + alias, alias, out);
    }
    return get(section, key, out);
  }
  template <typename T>
  bool get_node(const YAML::Node& parent, const std::string& name, const char* key, T& out) {
    if (!parent || !parent.IsMap() || !parent[key]) {
      error_ = path_.string() + ": " + name + ": missing";
      return false;
    }
    try {
      out = parent[key].as<T>();
    } catch (const YAML::Exception& e) {
      error_ = path_.string() + ": " + name + ": malformed: " + e.what();
      return false;
    }
    if constexpr (std::is_floating_point_v<T>) {
      if (!std::isfinite(out)) {
        error_ = path_.string() + ": " + name + ": must be finite";
        return false;
      }
    }
    return true;
  }
  [[nodiscard]] const YAML::Node& root() const noexcept { return root_; }

 private:
  const YAML::Node& root_;
  const std::filesystem::path& path_;
  std::string& error_;
};

}  // namespace

std::optional<WorldConfig> load_world_config(const std::filesystem::path& path, std::string& error) {
  const std::optional<YAML::Node> composed = yaml_config::load_composed(path, error);
  if (!composed) return std::nullopt;
  const YAML::Node root = *composed;
  Reader r(root, path, error);
  WorldConfig c;
  LaserParams& l = c.laser;
  const YAML::Node mount = root["robot"] ? root["robot"]["sensor_mount"] : YAML::Node();
  const bool ok = r.get_either("laser", "field_of_view_rad", "fov_rad", l.field_of_view_rad) &&
                  r.get("laser", "min_range_m", l.min_range_m) && r.get("laser", "max_range_m", l.max_range_m) &&
                  r.get("laser", "range_sigma_m", l.range_sigma_m) &&
                  r.get_either("laser", "incidence_limit_rad", "max_incidence_rad", l.incidence_limit_rad) &&
                  r.get("laser", "grazing_dropout_probability", l.grazing_dropout_probability) &&
                  r.get("laser", "grazing_range_sigma_m", l.grazing_range_sigma_m) &&
                  r.get("laser", "seed", l.seed) && r.get("robot", "radius_m", c.robot_radius_m) &&
                  r.get_node(mount, "robot.sensor_mount.x_m", "x_m", c.sensor_mount.x) &&
                  r.get_node(mount, "robot.sensor_mount.y_m", "y_m", c.sensor_mount.y) &&
                  r.get_node(mount, "robot.sensor_mount.yaw_rad", "yaw_rad", c.sensor_mount.theta) &&
                  r.get("map", "houseexpo_resolution_m", c.map.houseexpo_resolution_m) &&
                  r.get("map", "index_cell_m", c.map.index_cell_m) &&
                  r.get("map", "despeckle_cells", c.map.trace.despeckle_cells);
  if (!ok) return std::nullopt;
  if (const LaserParamError e = validate(l); e != LaserParamError::kOk) {
    error = path.string() + ": " + std::string(describe(e));
    return std::nullopt;
  }
  if (!(c.robot_radius_m > 0.0 && c.robot_radius_m < 5.0)) {
    error = path.string() + ": robot.radius_m must be in (0, 5) metres";
    return std::nullopt;
  }
  if (!(c.map.houseexpo_resolution_m >= 0.001 && c.map.houseexpo_resolution_m <= 1.0)) {
    error = path.string() + ": map.houseexpo_resolution_m must be in [0.001, 1] metres";
    return std::nullopt;
  }
  if (!(c.map.index_cell_m >= 0.01 && c.map.index_cell_m <= 100.0)) {
    error = path.string() + ": map.index_cell_m must be in [0.01, 100] metres";
    return std::nullopt;
  }
  if (c.map.trace.despeckle_cells < 0) {
    error = path.string() + ": map.despeckle_cells must be >= 0";
    return std::nullopt;
  }
  return c;
}

}  // namespace nbvscout::world
