#include "offboard/nbv_app/offboard_config.hpp"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <initializer_list>
#include <string_view>

#include "offboard/nbv/planner_config.hpp"
#include "yaml_config/compose.hpp"

namespace nbvscout::nbv_app {

namespace {

namespace fs = std::filesystem;

bool only_keys(const YAML::Node& node, const std::string& where, std::initializer_list<std::string_view> keys,
               std::string& error) {
  error = yaml_config::unknown_key(node, where, keys);
  return error.empty();
}

template <typename T>
bool get(const YAML::Node& node, const std::string& where, const char* key, T& out, std::string& error) {
  if (!node[key]) return true;
  try {
    out = node[key].as<T>();
  } catch (const YAML::Exception&) {
    error = where + "." + key + ": not a valid value ('" + (node[key].IsScalar() ? node[key].Scalar() : "a map") + "')";
    return false;
  }
  return true;
}

bool read_explorer(const YAML::Node& n, explorer::ExplorerParams& p, std::string& error) {
  const std::string w = "explorer";
  if (!n) return true;
  if (!only_keys(n, w,
                 {"resend_period_s", "arrival_tolerance_m", "waypoint_pass_m", "goal_timeout_s", "stop_grace_s",
                  "view_timeout_s", "view_rate_rad_s", "cruise_speed_m_s", "beam_increment_rad", "max_failed_in_row",
                  "relocalise_window_m", "relocalise_min_quality", "relocalise_attempts", "path_record_m",
                  "sensor_mount"},
                 error)) {
    return false;
  }
  bool ok = get(n, w, "resend_period_s", p.resend_period_s, error) &&
            get(n, w, "arrival_tolerance_m", p.arrival_tolerance_m, error) &&
            get(n, w, "waypoint_pass_m", p.waypoint_pass_m, error) && get(n, w, "goal_timeout_s", p.goal_timeout_s, error) &&
            get(n, w, "stop_grace_s", p.stop_grace_s, error) && get(n, w, "view_timeout_s", p.view_timeout_s, error) &&
            get(n, w, "view_rate_rad_s", p.view_rate_rad_s, error) &&
            get(n, w, "cruise_speed_m_s", p.cruise_speed_m_s, error) &&
            get(n, w, "beam_increment_rad", p.beam_increment_rad, error) &&
            get(n, w, "max_failed_in_row", p.max_failed_in_row, error) &&
            get(n, w, "relocalise_window_m", p.relocalise_window_m, error) &&
            get(n, w, "relocalise_min_quality", p.relocalise_min_quality, error) &&
            get(n, w, "relocalise_attempts", p.relocalise_attempts, error) &&
            get(n, w, "path_record_m", p.path_record_m, error);
  if (ok && n["sensor_mount"]) {
    const YAML::Node m = n["sensor_mount"];
    ok = only_keys(m, "explorer.sensor_mount", {"x_m", "y_m", "yaw_rad"}, error) &&
         get(m, "explorer.sensor_mount", "x_m", p.sensor_mount.x, error) &&
         get(m, "explorer.sensor_mount", "y_m", p.sensor_mount.y, error) &&
         get(m, "explorer.sensor_mount", "yaw_rad", p.sensor_mount.theta, error);
  }
  return ok;
}

}  // namespace

std::optional<OffboardConfig> load_offboard_config(const fs::path& path, std::string& error) {
  const std::string file = path.string();
  YAML::Node root;
  try {
    root = YAML::LoadFile(file);
  } catch (const YAML::Exception& e) {
    error = file + ": " + e.what();
    return std::nullopt;
  }
  const auto fail = [&](const std::string& why) {
    error = file + ": " + why;
    return std::nullopt;
  };
  if (!only_keys(root, "(top level)", {"link", "layout", "planner", "explorer", "journal", "output", "monitor"}, error)) {
    return fail(error);
  }
  const fs::path base = path.parent_path().empty() ? fs::path(".") : path.parent_path();
  OffboardConfig c;
  yaml_config::Section section;
  if (!yaml_config::compose_section(root, "link", base, section, error)) return fail(error);
  std::optional<link::LinkConfig> lc = link::parse_link_config(section.text, section.dir, error);
  if (!lc) return fail(section.where + ": " + error);
  c.link = *lc;
  if (!yaml_config::compose_section(root, "layout", base, section, error)) return fail(error);
  std::optional<layout::LayoutConfig> yc = layout::parse_layout_config(section.text, error);
  if (!yc) return fail(section.where + ": " + error);
  c.layout = *yc;
  if (!yaml_config::compose_section(root, "planner", base, section, error)) return fail(error);
  std::optional<nbv::PlannerParams> pc = nbv::parse_planner_config(section.text, error);
  if (!pc) return fail(section.where + ": " + error);
  c.planner = *pc;
  c.explorer.max_views = c.planner.exploration.max_views;
  if (root["explorer"]) {
    if (!yaml_config::compose_section(root, "explorer", base, section, error)) return fail(error);
    if (!read_explorer(section.node, c.explorer, error)) return fail(error);
  }
  if (const std::string_view e = explorer::validate(c.explorer); !e.empty()) return fail(std::string(e));
  const YAML::Node j = root["journal"];
  std::string journal;
  if (!j || !only_keys(j, "journal", {"path"}, error) || !get(j, "journal", "path", journal, error) || journal.empty()) {
    return fail(error.empty() ? "journal.path: required" : error);
  }
  c.journal_path = fs::path(journal).is_relative() ? base / journal : fs::path(journal);
  const YAML::Node o = root["output"];
  std::string out;
  if (!o || !only_keys(o, "output", {"dir", "loop_period_s"}, error) || !get(o, "output", "dir", out, error) ||
      !get(o, "output", "loop_period_s", c.loop_period_s, error) || out.empty()) {
    return fail(error.empty() ? "output.dir: required" : error);
  }
  if (!(c.loop_period_s > 0.0 && c.loop_period_s <= 0.1)) return fail("output.loop_period_s: must be in (0, 0.1] s");
  c.output_dir = fs::path(out).is_relative() ? base / out : fs::path(out);
  if (root["monitor"]) {
    std::optional<monitor::MonitorConfig> mc = monitor::monitor_config_from_yaml(root["monitor"], error);
    if (!mc) return fail("monitor: " + error);
    c.monitor = *mc;
  }
  return c;
}

}  // namespace nbvscout::nbv_app
