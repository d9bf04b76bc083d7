// PlannerConfig: the planner's parameters read from a YAML file
// (config/planner.yaml; each key's unit is in its name). Absent keys keep
// their defaults; unknown keys and non-numeric values are errors, so a typo
// never silently falls back to a default. The result is validated. The keys,
// units and docs are one field table (yaml_config/field_table.hpp).
//
// Memory: the parsed document while loading. Complexity: O(file size).
#pragma once

#include <filesystem>
#include <iosfwd>
#include <optional>
#include <string>
#include <string_view>

#include "offboard/nbv/planner_params.hpp"
#include "yaml_config/origins.hpp"

namespace nbvscout::nbv {

[[nodiscard]] std::optional<PlannerParams> parse_planner_config(std::string_view yaml, std::string& error);
[[nodiscard]] std::optional<PlannerParams> load_planner_config(const std::filesystem::path& path, std::string& error);
// Every field, one line each with its unit and the file it came from
// (`origins`, relative to the section), keys prefixed by `prefix`.
void print_planner_config(std::ostream& out, const PlannerParams& p, const std::string& prefix,
                          const yaml_config::Origins& origins);

}  // namespace nbvscout::nbv
