// SimConfig: the configuration of nbvscout-sim (config/sim.yaml), the
// emulated robot of a hardware-in-the-loop run, read once at start-up and
// validated before anything runs. Every key is required, so the file always
// states every unit; an error names the file and the key.
//
//   laser, robot, map   the world simulator's keys, as in config/world.yaml
//                       (read by world::load_world_config): the LMS model
//                       (field of view, r, R, eta, noise), the robot disc and
//                       its sensor mount, map reading
//   drives              the two CiA 402 drives as wired on the simulated robot
//                       (node ids, mirrored mounting), wheel slip and encoder
//                       noise, noise seed
//   kinematics          the true wheel radius, track width, encoder counts and
//                       gear ratio; config/base.yaml holds what the base
//                       controller believes (the shipped files agree; making
//                       them differ emulates a miscalibrated robot)
//   lms                 the emulated LMS 200: power-on baud rate, EEPROM write
//                       time, how long an unplugged sensor stays away
//   onboard             the onboard program's config files (relative to this
//                       file): the pty link goes at sick.yaml's sick.device,
//                       the drives join base.yaml's can.backend/can.interface
//   periods             state report period on stdout, and how often at least
//                       the drives' bus is serviced (their integration step)
//
// The keys, units, ranges and docs are field tables (yaml_config/
// field_table.hpp): world_config's and this loader's.
//
// Tool-side: yaml-cpp parses and allocates; O(file size).
#pragma once

#include <cstdint>
#include <filesystem>
#include <iosfwd>
#include <optional>
#include <string>

#include "onboard/base/base_config.hpp"
#include "sim/world/world_config.hpp"

namespace nbvscout::hil {

struct SimConfig {
  world::WorldConfig world;
  // node ids, inverted flags and the kinematics of the simulated robot; the
  // rest keeps BaseConfig's defaults (the drives' timing is written to them
  // over SDO by the controller).
  base::BaseConfig robot;
  double slip_left = 0.0;  // fraction of motor travel lost at the wheel, [0, 1)
  double slip_right = 0.0;
  double encoder_noise_counts = 0.0;  // standard deviation, counts
  std::uint32_t drive_seed = 1;
  std::uint32_t lms_power_on_baud = 9600;  // 9600, 38400 or 500000
  double lms_eeprom_write_s = 0.1;
  double lms_replug_after_s = 0.3;
  std::filesystem::path sick_config;  // absolute, or relative to the working directory
  std::filesystem::path base_config;
  double report_period_s = 0.1;
  double drive_step_s = 0.001;
};

// `origins`, if given, receives the file each key came from.
[[nodiscard]] std::optional<SimConfig> load_sim_config(const std::filesystem::path& path, std::string& error,
                                                       yaml_config::Origins* origins = nullptr);
// Every field, one line each with its unit and the file it came from.
void print_sim_config(std::ostream& out, const SimConfig& c, const yaml_config::Origins& origins);

}  // namespace nbvscout::hil
