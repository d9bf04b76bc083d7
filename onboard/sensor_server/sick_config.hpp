// Loading of config/sick.yaml: the LMS link (device path, rates, variant,
// time-outs), the fitter's parameters and the sensor server's start mode.
// Units are those the file states (seconds, metres, degrees). Run once at
// initialisation; it allocates and reports every problem as text, never by
// exception. Every message names the key (section.key) and, for a value out
// of range, the value found; a key the schema does not know is an error (a
// misspelt or wrongly suffixed key must not leave a default in place). The
// keys, units, ranges and docs are one field table (sick_config.cpp, read
// with yaml_config/field_table.hpp); the checks across keys follow as code.
#pragma once

#include <iosfwd>
#include <optional>
#include <string>

#include "onboard/sensor_server/sick_sensor_server.hpp"
#include "onboard/sick/lms_driver.hpp"
#include "yaml_config/origins.hpp"

namespace nbvscout::sensor_server {

struct StartMode {
  Mode mode = Mode::kContinuous;
  std::uint16_t value = 0;  // scans/s, batch size or mean-of
};

struct SickConfig {
  sick::DriverConfig driver;
  ServerConfig server;
  StartMode start;
};

// Reads and validates the file. nullopt with `error` set on any problem.
[[nodiscard]] std::optional<SickConfig> load_sick_config(const std::string& path, std::string& error);
// The same from YAML text (the file's content, or a section of a composed
// file such as config/robot.yaml); `error` is not prefixed with a file name.
[[nodiscard]] std::optional<SickConfig> parse_sick_config(const std::string& yaml_text, std::string& error);

// Parses "continuous", "rate:N", "batch:N" or "mean:N".
[[nodiscard]] std::optional<StartMode> parse_mode(const std::string& text);

// "continuous", "rate:N", ...: the text parse_mode reads back.
[[nodiscard]] std::string mode_text(const StartMode& m);

// Every field, one line each with its unit and the file it came from
// (`origins`, relative to the section), keys prefixed by `prefix`.
void print_sick_config(std::ostream& out, const SickConfig& c, const std::string& prefix,
                       const yaml_config::Origins& origins);

// Applies a start mode to a server.
[[nodiscard]] ServerStatus apply(const StartMode& m, SickSensorServer& server) noexcept;

}  // namespace nbvscout::sensor_server
