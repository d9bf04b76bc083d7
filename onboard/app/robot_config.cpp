#include "onboard/app/robot_config.hpp"

#include <array>
#include <cmath>
#include <numbers>
#include <string_view>

#include "hal/net/socket_address.hpp"
#include "onboard/runtime/schedule.hpp"
#include "yaml_config/field_table.hpp"

namespace nbvscout::app {

namespace {

namespace fs = std::filesystem;

using yaml_config::field;
using yaml_config::Section;
using yaml_config::compose_section;
using yaml_config::text_of;
using R = RuntimeConfig;
using S = SensingModel;

constexpr yaml_config::Range kAny{};

// robot.yaml's own sections; every key required (issue 13).
constexpr std::array<yaml_config::Field<R>, 9> kRuntime{
    field<&R::tick_period_s>("tick_period_s", "s", {0.0005, 0.02}, "timerfd period; divides 5, 10, 20 and 100 ms"),
    field<&R::sched_fifo>("sched_fifo", "", kAny, "SCHED_FIFO when permitted"),
    field<&R::sched_priority>("sched_priority", "", {1, 99}, "SCHED_FIFO priority"),
    field<&R::mlockall>("mlockall", "", kAny, "lock every page when permitted"),
    field<&R::cpu>("cpu", "", {-1, 1023}, "pin the loop to this CPU; -1: any"),
    field<&R::scan_queue>("scan_queue", "scans", {1, 16}, "scans between the Sick intake and the fit"),
    field<&R::stop_timeout_s>("stop_timeout_s", "s", {0.0, 30.0, true}, "longest wait for standstill on SIGTERM"),
    field<&R::view_settle_s>("view_settle_s", "s", {0.0, 5.0}, "360 deg view: rest before each scan"),
    field<&R::lock_dir>("lock_dir", "", kAny, "lock files of the serial device and the CAN node set"),
};
// max_range_m's lower end is min_range_m: checked after the read.
constexpr std::array<yaml_config::Field<S>, 3> kSensing{
    field<&S::min_range_m>("min_range_m", "m", {0.0, 80.0}, "r: shorter returns are dropped"),
    field<&S::max_range_m>("max_range_m", "m", kAny, "R: longest return trusted"),
    field<&S::max_incidence_rad>("max_incidence_rad", "rad", {0.0, std::numbers::pi / 2.0, true},
                                 "eta: most grazing incidence trusted"),
};
// fov_rad (alpha) is optional here, as each scan brings its own, but checked.
struct Fov {
  double fov_rad = std::numbers::pi;
};
constexpr std::array<yaml_config::Field<Fov>, 1> kFov{
    field<&Fov::fov_rad>("fov_rad", "rad", {0.0, 2.0 * std::numbers::pi, true}, "alpha: each scan's field of view"),
};

std::string check_runtime(const YAML::Node& node, RuntimeConfig& rt) {
  if (std::string e = yaml_config::read_table<R>(node, kRuntime, rt, "runtime", yaml_config::Presence::kRequired);
      !e.empty()) {
    return e;
  }
  if (!rt.lock_dir.is_absolute()) {
    return "runtime.lock_dir: must be an absolute directory path, got '" + rt.lock_dir.string() + "'";
  }
  const double us = rt.tick_period_s * 1e6;
  if (std::abs(us - std::round(us)) > 1e-6 || !runtime::tick_fits(static_cast<std::uint32_t>(std::lround(us)))) {
    return "runtime.tick_period_s: must divide every timer-released task's period (5, 10, 20, 100 ms), got " +
           text_of(rt.tick_period_s);
  }
  return {};
}

std::string check_sensing(const YAML::Node& node, SensingModel& s) {
  Fov fov;
  std::string e = yaml_config::read_table<S>(node, kSensing, s, "sensing", yaml_config::Presence::kRequired,
                                             {"fov_rad"});
  if (e.empty()) e = yaml_config::read_table<Fov>(node, kFov, fov, "sensing", yaml_config::Presence::kOptional,
                                                  {"min_range_m", "max_range_m", "max_incidence_rad"});
  if (e.empty()) e = yaml_config::out_of_range(s.max_range_m, {s.min_range_m, 81.9, true}, "m");
  if (!e.empty() && !e.starts_with("sensing")) e = "sensing.max_range_m: " + e;
  return e;
}

// protective_stop: robot: {radius_m, sensor_mount: {x_m, y_m, yaw_rad}}
// (robot_geometry.yaml) and margin_m; every key required.
using P = ProtectiveStopConfig;
constexpr std::array<yaml_config::Field<P>, 5> kProtectiveStop{
    field<&P::robot_radius_m>("robot.radius_m", "m", {0.0, 5.0, true}, "the disc that collides"),
    field<&P::sensor_mount, &core::Pose2::x>("robot.sensor_mount.x_m", "m", {-5.0, 5.0}, "laser mount, forward"),
    field<&P::sensor_mount, &core::Pose2::y>("robot.sensor_mount.y_m", "m", {-5.0, 5.0}, "laser mount, left"),
    field<&P::sensor_mount, &core::Pose2::theta>("robot.sensor_mount.yaw_rad", "rad",
                                                 {-std::numbers::pi, std::numbers::pi}, "laser mount, yaw"),
    field<&P::margin_m>("margin_m", "m", {0.0, 1.0}, "clearance kept at rest beyond the stopping distance"),
};

std::string check_start_mode(const sensor_server::StartMode& m) {
  using sensor_server::Mode;
  const unsigned v = m.value;
  switch (m.mode) {
    case Mode::kContinuous:
      return {};
    case Mode::kRate:
      return v == 1 || v == 5 || v == 30 ? std::string() : "server.mode: rate:N takes 1, 5 or 30 scans/s, got " + std::to_string(v);
    case Mode::kBatch:
      return v >= 1 && v <= sensor_server::SickSensorServer::kMaxBatch
                 ? std::string()
                 : "server.mode: batch:N takes 1..16 scans, got " + std::to_string(v);
    case Mode::kMean:
      return v >= 2 && v <= 250 ? std::string() : "server.mode: mean:N takes 2..250 scans, got " + std::to_string(v);
  }
  return "server.mode: unknown";
}

// Checks across sections, once each has passed its own loader.
std::string check_composition(const RobotConfig& c) {
  const base::BaseConfig& b = c.base.base;
  const link::CommandLimits& lim = c.link.client.limits;
  const double control_hz = 1e6 / runtime::spec(runtime::Task::kBaseControl).period_us;
  if (std::abs(b.loop_rate_hz - control_hz) > 1e-9) {
    return "base.control.loop_rate_hz: must be " + text_of(control_hz) +
           " Hz, the schedule's base-control rate, got " + text_of(b.loop_rate_hz);
  }
  const double motion_timeout = link::to_seconds(c.link.client.motion_timeout);
  if (std::abs(b.command_timeout_s - motion_timeout) > 1e-9) {
    return "base.control.command_timeout_s: must equal link limits.motion_timeout_s (" + text_of(motion_timeout) +
           " s): both are the motion watchdog, got " + text_of(b.command_timeout_s);
  }
  if (b.follower.cruise_speed_mps > lim.max_speed_m_s) {
    return "base.follower.cruise_speed_mps: must not exceed link limits.max_speed_m_s (" + text_of(lim.max_speed_m_s) +
           " m/s), got " + text_of(b.follower.cruise_speed_mps);
  }
  if (b.follower.rotate_speed_radps > lim.max_turn_rate_rad_s) {
    return "base.follower.rotate_speed_radps: must not exceed link limits.max_turn_rate_rad_s (" +
           text_of(lim.max_turn_rate_rad_s) + " rad/s), got " + text_of(b.follower.rotate_speed_radps);
  }
  if (!hal::net::SocketAddress::parse(c.link.server_host, c.link.server_port)) {
    return "link.link.server_host: must be a numeric IPv4 or IPv6 address (no DNS on the robot), got '" +
           c.link.server_host + "'";
  }
  if (const std::string e = check_start_mode(c.sick.start); !e.empty()) return "sick." + e;
  return {};
}

}  // namespace

std::optional<RobotConfig> load_robot_config(const fs::path& path, std::string& error) {
  const std::string name = path.string();
  YAML::Node root;
  try {
    root = YAML::LoadFile(name);
  } catch (const YAML::Exception& e) {
    error = name + ": " + e.what();
    return std::nullopt;
  }
  if (!root.IsMap()) {
    error = name + ": must be a mapping with sick:, base:, link:, sensing:, protective_stop: and runtime:";
    return std::nullopt;
  }
  fs::path dir = path.parent_path();
  std::string file = name;          // whose keys the sections' own overrides are
  yaml_config::Origins outer;       // with a file: at the top, the keys this file writes
  if (root["file"]) {
    // A robot file named at the top; this file's sections override its own
    // key by key, before any section's file: is read (a relative file: here
    // is relative to this file).
    if (!root["file"].IsScalar() || root["file"].Scalar().empty()) {
      error = name + ": file: must be a path";
      return std::nullopt;
    }
    fs::path inner = root["file"].Scalar();
    if (inner.is_relative()) inner = dir / inner;
    YAML::Node base_root;
    try {
      base_root = YAML::LoadFile(inner.string());
    } catch (const YAML::Exception& e) {
      error = name + ": file: cannot read " + inner.string() + ": " + e.what();
      return std::nullopt;
    }
    if (!base_root.IsMap() || base_root["file"]) {
      error = name + ": file: " + inner.string() + " must be a robot file's mapping (itself with no file: at the top)";
      return std::nullopt;
    }
    for (const auto& kv : root) {
      const std::string key = kv.first.as<std::string>();
      if (key == "file") continue;
      YAML::Node section = YAML::Clone(kv.second);
      if (section.IsMap() && section["file"] && section["file"].IsScalar()) {
        const fs::path f = section["file"].Scalar();
        if (f.is_relative()) section["file"] = (dir / f).string();
      }
      YAML::Node own = YAML::Clone(section);
      if (own.IsMap()) own.remove("file");
      yaml_config::Origins written;
      std::string ignored;  // a bad include is reported when the section is composed
      if (yaml_config::expand_includes(own, dir, key, ignored, 0, &written, name)) {
        for (const auto& [k, f] : written) outer[k.empty() ? key : key + "." + k] = f;
      }
      YAML::Node one(YAML::NodeType::Map);
      one[key] = section;
      yaml_config::merge_into(base_root, one);
    }
    root = base_root;
    dir = inner.parent_path();
    file = inner.string();
  }
  for (const auto& kv : root) {
    const std::string key = kv.first.as<std::string>();
    if (key != "sick" && key != "base" && key != "link" && key != "sensing" && key != "protective_stop" &&
        key != "runtime") {
      error = name + ": " + key + ": unknown section";
      return std::nullopt;
    }
  }
  RobotConfig c;
  c.path = path;
  std::string why;
  try {
    for (const char* section : {"sick", "base", "link", "sensing", "protective_stop", "runtime"}) {
      Section s;
      if (!compose_section(root, section, dir, s, why, file)) {
        error = name + ": " + why;
        return std::nullopt;
      }
      const std::string_view n = section;
      if (n == "sick") {
        auto sick = sensor_server::parse_sick_config(s.text, why);
        if (sick) c.sick = *sick;
      } else if (n == "base") {
        why = base::parse_base_config(s.text, c.base);
      } else if (n == "link") {
        auto link = link::parse_link_config(s.text, s.dir, why);
        if (link) c.link = *link;
      } else if (n == "sensing") {
        why = check_sensing(s.node, c.sensing);
        if (!why.empty() && s.where != "sensing") why = why.substr(std::string("sensing.").size());
      } else if (n == "protective_stop") {
        why = yaml_config::read_table<P>(s.node, kProtectiveStop, c.protective_stop, "protective_stop",
                                         yaml_config::Presence::kRequired);
        if (!why.empty() && s.where != "protective_stop") why = why.substr(std::string("protective_stop.").size());
      } else {
        why = check_runtime(s.node, c.runtime);
        if (!why.empty()) s.where = "";
      }
      if (!why.empty()) {
        error = name + ": " + (s.where.empty() || s.where == "sensing" || s.where == "protective_stop" ? "" : s.where + ": ") + why;
        return std::nullopt;
      }
      for (const auto& [k, f] : s.origins) c.origins[std::string(section) + "." + k] = f;
    }
  } catch (const YAML::Exception& e) {
    error = name + ": " + e.what();
    return std::nullopt;
  }
  yaml_config::override_origins(c.origins, outer);
  if (std::string e = check_composition(c); !e.empty()) {
    error = name + ": " + e;
    return std::nullopt;
  }
  return c;
}

void print_robot_config(std::ostream& out, const RobotConfig& c) {
  using yaml_config::origins_under;
  sensor_server::print_sick_config(out, c.sick, "sick", origins_under(c.origins, "sick"));
  base::print_base_config(out, c.base, "base", origins_under(c.origins, "base"));
  link::print_link_config(out, c.link, "link", origins_under(c.origins, "link"));
  const yaml_config::Origins sensing = origins_under(c.origins, "sensing");
  yaml_config::print_table<S>(out, kSensing, c.sensing, "sensing", sensing);
  yaml_config::print_table<P>(out, kProtectiveStop, c.protective_stop, "protective_stop",
                              origins_under(c.origins, "protective_stop"));
  yaml_config::print_table<R>(out, kRuntime, c.runtime, "runtime", origins_under(c.origins, "runtime"));
}

}  // namespace nbvscout::app
