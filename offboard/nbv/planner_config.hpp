// PlannerConfig: the planner's parameters read from a YAML file
// (config/planner.yaml; each key's unit is in its name). Absent keys keep
// their defaults; unknown keys and non-numeric values are errors, so a typo
// never silently falls back to a default. The result is validated.
//
// Memory: the parsed document while loading. Complexity: O(file size).
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>

#include "offboard/nbv/planner_params.hpp"

namespace nbvscout::nbv {

[[nodiscard]] std::optional<PlannerParams> parse_planner_config(std::string_view yaml, std::string& error);
[[nodiscard]] std::optional<PlannerParams> load_planner_config(const std::filesystem::path& path, std::string& error);

}  // namespace nbvscout::nbv
