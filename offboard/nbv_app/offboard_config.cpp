#include "offboard/nbv_app/offboard_config.hpp"

#include <array>
#include <ostream>

#include "offboard/nbv/planner_config.hpp"
#include "yaml_config/field_table.hpp"

namespace nbvscout::nbv_app {

namespace {

namespace fs = std::filesystem;

using yaml_config::field;
using E = explorer::ExplorerParams;
using C = OffboardConfig;

constexpr yaml_config::Range kAny{};

// explorer:, every key optional (ExplorerParams' initialisers are the
// defaults; max_views is planner.exploration.max_views); the ranges are
// explorer::validate()'s, after the read.
constexpr std::array<yaml_config::Field<E>, 26> kExplorer{
    field<&E::resend_period_s>("resend_period_s", "s", kAny, "the remaining path is sent again this often"),
    field<&E::arrival_tolerance_m>("arrival_tolerance_m", "m", kAny, "at the goal when the odometry is this close"),
    field<&E::waypoint_pass_m>("waypoint_pass_m", "m", kAny, "a waypoint this close is passed"),
    field<&E::goal_timeout_s>("goal_timeout_s", "s", kAny, "plus twice the path at cruise speed: goal given up"),
    field<&E::stop_grace_s>("stop_grace_s", "s", kAny, "kStopped/kFault this long after a path fails the goal"),
    field<&E::view_timeout_s>("view_timeout_s", "s", kAny, "a 360 deg view not finished in this is asked again"),
    field<&E::view_rate_rad_s>("view_rate_rad_s", "rad/s", kAny, "turn rate between the view's scans"),
    field<&E::cruise_speed_m_s>("cruise_speed_m_s", "m/s", kAny, "sent with each waypoint"),
    field<&E::beam_increment_rad>("beam_increment_rad", "rad", kAny, "bearings at which polylines are cast"),
    field<&E::max_failed_in_row>("max_failed_in_row", "", kAny, "goals given up in a row that end the run"),
    field<&E::relocalise_window_m>("relocalise_window_m", "m", kAny, "after a reboot: search this near the last pose"),
    field<&E::relocalise_min_quality>("relocalise_min_quality", "", kAny, "... accepted at this matched share"),
    field<&E::relocalise_attempts>("relocalise_attempts", "", kAny, "failed relocalisation views that end the run"),
    field<&E::path_record_m>("path_record_m", "m", kAny, "path_m is journaled each time it grows this much"),
    field<&E::track_while_driving>("track_while_driving", "", kAny, "align streamed scans while driving and move the estimate"),
    field<&E::track_min_quality>("track_min_quality", "", kAny, "... taken at this matched share"),
    field<&E::track_sigma_m>("track_sigma_m", "m", kAny, "the estimate's translation sigma at a merged stop"),
    field<&E::track_sigma_rad>("track_sigma_rad", "rad", kAny, "... and its heading sigma"),
    field<&E::track_sigma_per_m>("track_sigma_per_m", "m/m", kAny, "odometry's translation sigma per metre driven"),
    field<&E::track_sigma_rad_per_m>("track_sigma_rad_per_m", "rad/m", kAny, "odometry's heading sigma per metre driven"),
    field<&E::track_sigma_rad_per_rad>("track_sigma_rad_per_rad", "rad/rad", kAny, "odometry's heading sigma per radian turned"),
    field<&E::track_gate_chi2>("track_gate_chi2", "", kAny, "a tracked alignment beyond this chi-square is left out"),
    field<&E::view_turn_translation_sigma_m>("view_turn_translation_sigma_m", "m", kAny, "odometry's translation sigma between a view's stops"),
    field<&E::sensor_mount, &core::Pose2::x>("sensor_mount.x_m", "m", kAny, "the laser on the base, forward"),
    field<&E::sensor_mount, &core::Pose2::y>("sensor_mount.y_m", "m", kAny, "the laser on the base, left"),
    field<&E::sensor_mount, &core::Pose2::theta>("sensor_mount.yaw_rad", "rad", kAny, "the laser's yaw on the base"),
};
constexpr std::array<yaml_config::Field<E>, 1> kMaxViews{
    field<&E::max_views>("max_views", "", kAny, "360 deg views before the run gives up"),
};
// journal: and output:, every key but loop_period_s required.
constexpr std::array<yaml_config::Field<C>, 2> kFiles{
    field<&C::journal_path>("journal.path", "", kAny, "write-ahead log of the session (relative: to the file)"),
    field<&C::output_dir>("output.dir", "", kAny, "layout.json, layout.svg, report.json (relative: to the file)"),
};
constexpr std::array<yaml_config::Field<C>, 1> kLoop{
    field<&C::loop_period_s>("output.loop_period_s", "s", {0.0, 0.1, true}, "longest wait for the link per pass"),
};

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
  error = yaml_config::unknown_key(root, "", {"link", "layout", "planner", "explorer", "journal", "output", "monitor"});
  if (!error.empty()) return fail(error);
  const fs::path base = path.parent_path().empty() ? fs::path(".") : path.parent_path();
  OffboardConfig c;
  yaml_config::Section s;
  const auto compose = [&](const char* name) {
    if (!yaml_config::compose_section(root, name, base, s, error, file)) return false;
    for (const auto& [k, f] : s.origins) c.origins[std::string(name) + "." + k] = f;
    return true;
  };
  if (!compose("link")) return fail(error);
  std::optional<link::LinkConfig> lc = link::parse_link_config(s.text, s.dir, error);
  if (!lc) return fail(s.where + ": " + error);
  c.link = *lc;
  if (!compose("layout")) return fail(error);
  std::optional<layout::LayoutConfig> yc = layout::parse_layout_config(s.text, error);
  if (!yc) return fail(s.where + ": " + error);
  c.layout = *yc;
  if (!compose("planner")) return fail(error);
  std::optional<nbv::PlannerParams> pc = nbv::parse_planner_config(s.text, error);
  if (!pc) return fail(s.where + ": " + error);
  c.planner = *pc;
  c.explorer.max_views = c.planner.exploration.max_views;
  if (root["explorer"]) {
    if (!compose("explorer")) return fail(error);
    error = yaml_config::read_table<E>(s.node, kExplorer, c.explorer, "explorer", yaml_config::Presence::kOptional);
    if (!error.empty()) return fail(error);
  }
  if (const std::string_view e = explorer::validate(c.explorer); !e.empty()) return fail(std::string(e));
  if (const std::string e = explorer::validate_with_path_clearance(c.explorer, c.planner.path.clearance_m); !e.empty()) {
    return fail(e);
  }
  for (const char* name : {"journal", "output"}) {
    if (root[name] && !compose(name)) return fail(error);
  }
  error = yaml_config::read_table<C>(root, kFiles, c, "", yaml_config::Presence::kRequired,
                                     {"link", "layout", "planner", "explorer", "monitor", "output.loop_period_s"});
  if (error.empty()) {
    error = yaml_config::read_table<C>(root, kLoop, c, "", yaml_config::Presence::kOptional,
                                       {"link", "layout", "planner", "explorer", "monitor", "journal.path", "output.dir"});
  }
  if (!error.empty()) return fail(error);
  if (c.journal_path.is_relative()) c.journal_path = base / c.journal_path;
  if (c.output_dir.is_relative()) c.output_dir = base / c.output_dir;
  if (root["monitor"]) {
    if (!compose("monitor")) return fail(error);
    std::optional<monitor::MonitorConfig> mc = monitor::monitor_config_from_yaml(s.node, error);
    if (!mc) return fail(error);
    c.monitor = *mc;
  }
  return c;
}

void print_offboard_config(std::ostream& out, const OffboardConfig& c) {
  using yaml_config::origins_under;
  link::print_link_config(out, c.link, "link", origins_under(c.origins, "link"));
  layout::print_layout_config(out, c.layout, "layout", origins_under(c.origins, "layout"));
  nbv::print_planner_config(out, c.planner, "planner", origins_under(c.origins, "planner"));
  const yaml_config::Origins explorer = origins_under(c.origins, "explorer");
  yaml_config::print_table<E>(out, kExplorer, c.explorer, "explorer", explorer);
  const auto views = c.origins.find("planner.exploration.max_views");
  yaml_config::print_table<E>(out, kMaxViews, c.explorer, "explorer",
                              {{"max_views", views == c.origins.end() ? "default" : views->second}});
  yaml_config::print_table<C>(out, kFiles, c, "", c.origins);
  yaml_config::print_table<C>(out, kLoop, c, "", c.origins);
  monitor::print_monitor_config(out, c.monitor, "monitor", origins_under(c.origins, "monitor"));
}

}  // namespace nbvscout::nbv_app
