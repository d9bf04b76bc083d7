// LayoutConfig: the layout's parameters and the fitter's, read from a YAML
// file (config/layout.yaml; every key states its unit in its name: _m
// metres, _rad radians, _m2 square metres). Keys that are absent keep their
// defaults; unknown keys and values that are not numbers are errors, so a
// typo never silently falls back to a default. The result is validated.
// One field table (yaml_config/field_table.hpp) lists every key with its
// unit and doc, for reading, dumping and --print-config.
//
// Memory: the parsed document while loading. Complexity: O(file size).
#pragma once

#include <filesystem>
#include <iosfwd>
#include <optional>
#include <string>
#include <string_view>

#include "offboard/layout/layout_params.hpp"
#include "onboard/fit/fit_params.hpp"
#include "yaml_config/origins.hpp"

namespace nbvscout::layout {

struct LayoutConfig {
  LayoutParams layout;
  fit::FitParams fit;
};

[[nodiscard]] std::optional<LayoutConfig> parse_layout_config(std::string_view yaml, std::string& error);
[[nodiscard]] std::optional<LayoutConfig> load_layout_config(const std::filesystem::path& path, std::string& error);
// Every key with its value, in the same sections (what --print-config shows).
[[nodiscard]] std::string dump_layout_config(const LayoutConfig& config);
// Every field, one line each with its unit and the file it came from
// (`origins`, relative to the section), keys prefixed by `prefix`.
void print_layout_config(std::ostream& out, const LayoutConfig& c, const std::string& prefix,
                         const yaml_config::Origins& origins);

}  // namespace nbvscout::layout
