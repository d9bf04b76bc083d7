#include "sim/hil/sim_config.hpp"

#include <array>

#include "yaml_config/field_table.hpp"

namespace nbvscout::hil {

namespace {

using yaml_config::field;
using C = SimConfig;
using B = base::BaseConfig;
using D = base::DriveConfig;

constexpr yaml_config::Range kFinite{-yaml_config::kNoLimit, yaml_config::kNoLimit, true, true};
constexpr yaml_config::Range kSlip{0.0, 1.0, false, true};

// sim.yaml's own sections (laser:, robot:, map: are world.yaml's); every key
// required; base::validate() and the LMS baud check follow the read.
constexpr std::array<yaml_config::Field<C>, 19> kFields{
    field<&C::robot, &B::left, &D::node_id>("drives.left.node_id", "", {1, 127}, "CANopen node id"),
    field<&C::robot, &B::left, &D::inverted>("drives.left.inverted", "", {}, "mounted mirrored"),
    field<&C::robot, &B::right, &D::node_id>("drives.right.node_id", "", {1, 127}, "CANopen node id"),
    field<&C::robot, &B::right, &D::inverted>("drives.right.inverted", "", {}, "mounted mirrored"),
    field<&C::slip_left>("drives.slip_left", "", kSlip, "share of motor travel lost at the left wheel"),
    field<&C::slip_right>("drives.slip_right", "", kSlip, "share of motor travel lost at the right wheel"),
    field<&C::encoder_noise_counts>("drives.encoder_noise_counts", "counts", {0.0, yaml_config::kNoLimit, false, true},
                                    "encoder noise standard deviation"),
    field<&C::drive_seed>("drives.seed", "", {}, "drive noise seed"),
    field<&C::robot, &B::wheel_radius_m>("kinematics.wheel_radius_m", "m", kFinite, "the true wheel radius"),
    field<&C::robot, &B::track_width_m>("kinematics.track_width_m", "m", kFinite, "the true track width"),
    field<&C::robot, &B::counts_per_rev>("kinematics.encoder_counts_per_rev", "", kFinite, "counts per motor turn"),
    field<&C::robot, &B::gear_ratio>("kinematics.gear_ratio", "", kFinite, "motor turns per wheel turn"),
    field<&C::lms_power_on_baud>("lms.power_on_baud", "baud", {}, "the emulated LMS's rate at power-on"),
    field<&C::lms_eeprom_write_s>("lms.eeprom_write_s", "s", {0.0, 10.0}, "EEPROM write time"),
    field<&C::lms_replug_after_s>("lms.replug_after_s", "s", {0.0, 3600.0, true}, "an unplugged LMS stays away this long"),
    field<&C::sick_config>("onboard.sick_config", "", {}, "the onboard sick.yaml (relative: to this file)"),
    field<&C::base_config>("onboard.base_config", "", {}, "the onboard base.yaml (relative: to this file)"),
    field<&C::report_period_s>("periods.report_s", "s", {0.001, 60.0}, "state report period on stdout"),
    field<&C::drive_step_s>("periods.drive_step_s", "s", {0.0001, 0.01}, "the drives' integration step"),
};

// base.yaml's drives: keys the simulated drives take over SDO from the
// controller instead (sim.yaml includes base.yaml#drives whole).
const std::initializer_list<std::string_view> kOthers{
    "laser", "robot", "map", "drives.master_node_id", "drives.master_heartbeat_timeout_s",
    "drives.heartbeat_period_s", "drives.heartbeat_loss_periods", "drives.sdo_timeout_s", "drives.sdo_retries",
    "drives.boot_timeout_s", "drives.boot_retries", "drives.quick_stop_decel_mps2", "drives.profile_accel_mps2"};

}  // namespace

std::optional<SimConfig> load_sim_config(const std::filesystem::path& path, std::string& error,
                                         yaml_config::Origins* origins) {
  const std::optional<YAML::Node> root = yaml_config::load_composed(path, error, origins);
  if (!root) return std::nullopt;
  SimConfig c;
  error = world::parse_world_config(*root, c.world, {"drives", "kinematics", "lms", "onboard", "periods"});
  if (error.empty()) {
    error = yaml_config::read_table<C>(*root, kFields, c, "", yaml_config::Presence::kRequired, kOthers);
  }
  if (error.empty() && c.robot.left.node_id == c.robot.right.node_id) {
    error = "drives.left.node_id and drives.right.node_id must be distinct CANopen node ids 1..127";
  }
  // The master's id must differ from the drives' for validate(); it is the
  // controller's business, so any free id does.
  for (std::uint8_t id = 127; id > 0; --id) {
    if (id != c.robot.left.node_id && id != c.robot.right.node_id) {
      c.robot.master_node_id = id;
      break;
    }
  }
  if (error.empty()) {
    if (const base::ConfigError e = base::validate(c.robot); e != base::ConfigError::kOk) error = base::describe(e);
  }
  if (error.empty() && c.lms_power_on_baud != 9600 && c.lms_power_on_baud != 38400 && c.lms_power_on_baud != 500000) {
    error = "lms.power_on_baud: must be 9600, 38400 or 500000 baud, got " + std::to_string(c.lms_power_on_baud);
  }
  if (!error.empty()) {
    error = path.string() + ": " + error;
    return std::nullopt;
  }
  if (c.sick_config.is_relative()) c.sick_config = path.parent_path() / c.sick_config;
  if (c.base_config.is_relative()) c.base_config = path.parent_path() / c.base_config;
  return c;
}

void print_sim_config(std::ostream& out, const SimConfig& c, const yaml_config::Origins& origins) {
  world::print_world_config(out, c.world, origins);
  yaml_config::print_table<C>(out, kFields, c, "", origins);
}

}  // namespace nbvscout::hil
