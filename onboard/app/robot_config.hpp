// RobotConfig: config/robot.yaml, the onboard program's one configuration,
// composed of the sections the existing loaders read (sick, base, link) and
// its own runtime:, sensing: and protective_stop: sections. Every section is
// required, and so is every key of runtime:, sensing: and protective_stop:
// (as every key of link: is): a robot must not run on defaults nobody wrote
// down. protective_stop: is usually `file: protective_stop.yaml`, which
// names robot_geometry.yaml for the disc's radius and the sensor mount.
//
// Each of sick:, base: and link: is a mapping that either holds the whole
// section inline, or names a file with `file:` (relative to robot.yaml) and
// may override any of that file's keys beside it (mappings merge key by key,
// anything else replaces):
//   base:
//     file: base.yaml
//     can: {backend: virtual, interface: nbvscout}
// sensing: is composed the same way (config/robot.yaml: `file: sensing.yaml`,
// the one declaration of r, R, eta). A `file:` at the top names a robot file
// whose sections this file's override key by key (robot-emulators.yaml is
// robot.yaml plus the emulators' bus, address and runtime). The composer is
// yaml_config/compose.hpp, shared with every other loader.
// The merged section is handed to that section's own loader
// (parse_sick_config, parse_base_config, parse_link_config), so there is
// one parser per section. Then the composition is checked across sections
// (the base-control rate is the schedule's, the base's motion watchdog is
// the link's, the follower stays inside the link's command limits, the link
// server address is numeric). Every error is one line naming robot.yaml,
// the section and the key, and nothing here touches a device, so the
// program exits before opening any. Each section's keys, units, ranges and
// docs are its loader's field table (yaml_config/field_table.hpp); the
// composer records which file each value came from, and
// print_robot_config lists them (--print-config).
//
// Start-up only: it allocates and uses yaml-cpp. O(file sizes).
#pragma once

#include <filesystem>
#include <iosfwd>
#include <optional>
#include <string>

#include "offboard_link/link_config.hpp"
#include "onboard/app/runtime_config.hpp"
#include "onboard/base/base_config_loader.hpp"
#include "onboard/sensor_server/sick_config.hpp"

namespace nbvscout::app {

struct RobotConfig {
  std::filesystem::path path;
  sensor_server::SickConfig sick;
  base::LoadedBaseConfig base;
  link::LinkConfig link;
  RuntimeConfig runtime;
  SensingModel sensing;
  ProtectiveStopConfig protective_stop;
  yaml_config::Origins origins;  // "base.kinematics.wheel_radius_m" -> the file it came from
};

[[nodiscard]] std::optional<RobotConfig> load_robot_config(const std::filesystem::path& path, std::string& error);

// Every effective value, one line each: key, value, unit, the file it came
// from, a one-line doc (nbvscout-onboard --print-config).
void print_robot_config(std::ostream& out, const RobotConfig& c);

}  // namespace nbvscout::app
