#include "sim/world/world_config.hpp"

#include <array>

#include "yaml_config/field_table.hpp"

namespace nbvscout::world {

namespace {

using yaml_config::field;
using C = WorldConfig;
using L = LaserParams;

constexpr yaml_config::Range kFinite{-yaml_config::kNoLimit, yaml_config::kNoLimit, true, true};

// world.yaml (laser: is sensing.yaml's fov_rad, r, R, eta plus the noise);
// every key required; the ranges across keys are validate()'s, after the read.
constexpr std::array<yaml_config::Field<C>, 15> kFields{
    field<&C::laser, &L::field_of_view_rad>("laser.fov_rad", "rad", kFinite, "alpha, centred on the sensor's x axis"),
    field<&C::laser, &L::min_range_m>("laser.min_range_m", "m", kFinite, "r: shorter returns are dropped"),
    field<&C::laser, &L::max_range_m>("laser.max_range_m", "m", kFinite, "R: nothing returns from farther"),
    field<&C::laser, &L::range_sigma_m>("laser.range_sigma_m", "m", kFinite, "Gaussian range noise"),
    field<&C::laser, &L::incidence_limit_rad>("laser.max_incidence_rad", "rad", kFinite,
                                              "eta: beyond it returns are grazing"),
    field<&C::laser, &L::grazing_dropout_probability>("laser.grazing_dropout_probability", "", kFinite,
                                                      "beyond eta: chance that a beam returns nothing"),
    field<&C::laser, &L::grazing_range_sigma_m>("laser.grazing_range_sigma_m", "m", kFinite,
                                                "beyond eta: noise of the beams that do return"),
    field<&C::laser, &L::seed>("laser.seed", "", {}, "noise generator seed"),
    field<&C::robot_radius_m>("robot.radius_m", "m", {0.0, 5.0, true, true}, "the disc that collides with the walls"),
    field<&C::sensor_mount, &core::Pose2::x>("robot.sensor_mount.x_m", "m", kFinite, "the laser on the base, forward"),
    field<&C::sensor_mount, &core::Pose2::y>("robot.sensor_mount.y_m", "m", kFinite, "the laser on the base, left"),
    field<&C::sensor_mount, &core::Pose2::theta>("robot.sensor_mount.yaw_rad", "rad", kFinite, "the laser's yaw"),
    field<&C::map, &MapLoadParams::houseexpo_resolution_m>("map.houseexpo_resolution_m", "m", {0.001, 1.0},
                                                           "raster step for HouseExpo contours"),
    field<&C::map, &MapLoadParams::index_cell_m>("map.index_cell_m", "m", {0.01, 100.0},
                                                 "edge of the ray-casting grid's cells"),
    field<&C::map, &MapLoadParams::trace, &TraceParams::despeckle_cells>("map.despeckle_cells", "", {0, 1e9},
                                                                         "drop blobs of at most this many cells"),
};

}  // namespace

std::string parse_world_config(const YAML::Node& root, WorldConfig& c, std::initializer_list<std::string_view> extra) {
  std::string e = yaml_config::read_table<C>(root, kFields, c, "", yaml_config::Presence::kRequired, extra);
  if (e.empty() && validate(c.laser) != LaserParamError::kOk) e = std::string(describe(validate(c.laser)));
  return e;
}

std::optional<WorldConfig> load_world_config(const std::filesystem::path& path, std::string& error) {
  const std::optional<YAML::Node> root = yaml_config::load_composed(path, error);
  if (!root) return std::nullopt;
  WorldConfig c;
  error = parse_world_config(*root, c, {});
  if (error.empty()) return c;
  error = path.string() + ": " + error;
  return std::nullopt;
}

void print_world_config(std::ostream& out, const WorldConfig& c, const yaml_config::Origins& origins) {
  yaml_config::print_table<C>(out, kFields, c, "", origins);
}

}  // namespace nbvscout::world
