// Loads BaseConfig (and the CAN bus to use) from a YAML file such as
// config/base.yaml, at start-up, before the loop runs (so it may allocate).
// Every key is optional and defaults to BaseConfig's value; an unknown key,
// a value of the wrong type or a value that fails validate() is an error
// naming the key. The keys, units, ranges and docs are one field table
// (base_config_loader.cpp, read with yaml_config/field_table.hpp).
// yaml-cpp reports parse errors by exception; they are caught here
// (YAML::Exception only) and returned as text.
#pragma once

#include <iosfwd>
#include <string>

#include "onboard/base/base_config.hpp"
#include "yaml_config/origins.hpp"

namespace nbvscout::base {

struct CanBusSelection {
  std::string backend = "socketcan";  // "socketcan" or "virtual"
  std::string interface = "can0";     // SocketCAN interface, or the virtual bus name
};

struct LoadedBaseConfig {
  BaseConfig base;
  CanBusSelection can;
};

// Empty string on success, else the error.
[[nodiscard]] std::string load_base_config(const std::string& path, LoadedBaseConfig& out);
[[nodiscard]] std::string parse_base_config(const std::string& yaml_text, LoadedBaseConfig& out);

// Every field, one line each with its unit and the file it came from
// (`origins`, relative to the section), keys prefixed by `prefix`.
void print_base_config(std::ostream& out, const LoadedBaseConfig& c, const std::string& prefix,
                       const yaml_config::Origins& origins);

}  // namespace nbvscout::base
