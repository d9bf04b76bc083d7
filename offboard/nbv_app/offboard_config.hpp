// OffboardConfig: config/offboard.yaml, the offboard NBV process's
// configuration, read and validated once at start-up. The link:, layout:
// and planner: sections each name a section file (relative to the YAML
// file) with `file:` and may override any of its keys; mappings merge key
// by key (yaml_config/compose.hpp, the composer robot_config uses too; an
// included file's own `file:` keys, such as layout.yaml's
// `sensing: {file: sensing.yaml}`, are expanded relative to it), then the
// section's own loader (link_config, layout_config, planner_config) checks
// it, so its messages name the key. explorer: (whose sensor_mount is
// robot_geometry.yaml's), journal:, output: and monitor: are read here;
// unknown keys are errors. Each section's keys, units and docs are its
// loader's field table (yaml_config/field_table.hpp); the composer records
// which file each value came from, and print_offboard_config lists them
// (nbvscout-nbv --print-config).
//
// Memory: the returned struct. load is O(file sizes).
#pragma once

#include <filesystem>
#include <iosfwd>
#include <optional>
#include <string>

#include "offboard/explorer/explorer_params.hpp"
#include "offboard/layout/layout_config.hpp"
#include "offboard/monitor/monitor_config.hpp"
#include "offboard/nbv/planner_params.hpp"
#include "offboard_link/link_config.hpp"

namespace nbvscout::nbv_app {

struct OffboardConfig {
  link::LinkConfig link;
  layout::LayoutConfig layout;
  nbv::PlannerParams planner;
  explorer::ExplorerParams explorer;
  monitor::MonitorConfig monitor;
  std::filesystem::path journal_path;
  std::filesystem::path output_dir;
  double loop_period_s = 0.01;
  yaml_config::Origins origins;  // "layout.sensing.max_range_m" -> the file it came from
};

[[nodiscard]] std::optional<OffboardConfig> load_offboard_config(const std::filesystem::path& path, std::string& error);

// Every effective value, one line each: key, value, unit, the file it came
// from, a one-line doc.
void print_offboard_config(std::ostream& out, const OffboardConfig& c);

}  // namespace nbvscout::nbv_app
