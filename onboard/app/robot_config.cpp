#include "onboard/app/robot_config.hpp"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <initializer_list>
#include <numbers>
#include <string_view>
#include <type_traits>
#include <vector>

#include "hal/net/socket_address.hpp"
#include "onboard/runtime/schedule.hpp"
#include "yaml_config/compose.hpp"

namespace nbvscout::app {

namespace {

namespace fs = std::filesystem;

using yaml_config::Section;
using yaml_config::compose_section;
using yaml_config::text_of;

// Reads the robot file's own sections; keeps the first problem, naming the
// key. The section and each of its keys are required, as in link:.
class Reader {
 public:
  Reader(const YAML::Node& root, const char* section, std::initializer_list<std::string_view> keys)
      : node_(root[section]), section_(section) {
    if (!node_) {
      error = section_ + ": section missing";
      return;
    }
    if (!node_.IsMap()) {
      error = section_ + ": must be a mapping";
      return;
    }
    std::vector<std::string> seen;
    for (const auto& kv : node_) {
      const std::string key = kv.first.as<std::string>();
      bool ok = false;
      for (const std::string_view k : keys) ok = ok || key == k;
      if (!ok) {
        error = section_ + "." + key + ": unknown key";
        return;
      }
      for (const std::string& k : seen) {
        if (k == key) {
          error = section_ + "." + key + ": given twice";
          return;
        }
      }
      seen.push_back(key);
    }
  }

  template <typename T>
  void get(const char* key, T& out) {
    if (!error.empty()) return;
    const YAML::Node v = node_[key];
    if (!v || v.IsNull()) {
      error = section_ + "." + key + ": missing";
      return;
    }
    try {
      out = v.as<T>();
    } catch (const YAML::Exception&) {
      const char* kind = std::is_same_v<T, bool>          ? "true or false"
                         : std::is_same_v<T, std::string> ? "a path"
                         : std::is_integral_v<T>          ? "a whole number"
                                                          : "a number";
      error = section_ + "." + key + ": expected " + kind + ", got '" + (v.IsScalar() ? v.Scalar() : "a list or map") + "'";
    }
  }

  void range(const char* key, double v, double lo, double hi, const char* unit, bool lo_open = false) {
    if (!error.empty()) return;
    if (!std::isfinite(v) || v > hi || v < lo || (lo_open && v == lo)) {
      error = section_ + "." + key + ": must be in " + (lo_open ? "(" : "[") + text_of(lo) + ", " + text_of(hi) + "]" +
              (unit[0] != '\0' ? std::string(" ") + unit : std::string()) + ", got " + text_of(v);
    }
  }

  std::string error;

 private:
  YAML::Node node_;
  std::string section_;
};

std::string check_runtime(const YAML::Node& root, RuntimeConfig& rt) {
  Reader r(root, "runtime",
           {"tick_period_s", "sched_fifo", "sched_priority", "mlockall", "cpu", "scan_queue", "stop_timeout_s",
            "view_settle_s", "lock_dir"});
  r.get("tick_period_s", rt.tick_period_s);
  r.get("sched_fifo", rt.sched_fifo);
  r.get("sched_priority", rt.sched_priority);
  r.get("mlockall", rt.mlockall);
  r.get("cpu", rt.cpu);
  r.get("scan_queue", rt.scan_queue);
  r.get("stop_timeout_s", rt.stop_timeout_s);
  r.get("view_settle_s", rt.view_settle_s);
  std::string lock_dir;
  r.get("lock_dir", lock_dir);
  if (r.error.empty()) {
    rt.lock_dir = lock_dir;
    if (!rt.lock_dir.is_absolute()) {
      r.error = "runtime.lock_dir: must be an absolute directory path, got '" + lock_dir + "'";
    }
  }
  r.range("tick_period_s", rt.tick_period_s, 0.0005, 0.02, "s");
  if (r.error.empty()) {
    const double us = rt.tick_period_s * 1e6;
    if (std::abs(us - std::round(us)) > 1e-6 || !runtime::tick_fits(static_cast<std::uint32_t>(std::lround(us)))) {
      r.error = "runtime.tick_period_s: must divide every timer-released task's period (5, 10, 20, 100 ms), got " +
                text_of(rt.tick_period_s);
    }
  }
  r.range("sched_priority", rt.sched_priority, 1, 99, "");
  r.range("cpu", rt.cpu, -1, 1023, "");
  r.range("scan_queue", static_cast<double>(rt.scan_queue), 1, 16, "scans");
  r.range("stop_timeout_s", rt.stop_timeout_s, 0.0, 30.0, "s", true);
  r.range("view_settle_s", rt.view_settle_s, 0.0, 5.0, "s");
  return r.error;
}

// sensing: is usually `file: sensing.yaml`, the one declaration of the
// sensing model; its fov_rad (alpha) is optional here, as each scan brings
// its own, but checked.
std::string check_sensing(const YAML::Node& root, SensingModel& s) {
  Reader r(root, "sensing", {"fov_rad", "min_range_m", "max_range_m", "max_incidence_rad"});
  if (r.error.empty() && root["sensing"]["fov_rad"]) {
    double fov = 0.0;
    r.get("fov_rad", fov);
    r.range("fov_rad", fov, 0.0, 2.0 * std::numbers::pi, "rad", true);
  }
  r.get("min_range_m", s.min_range_m);
  r.get("max_range_m", s.max_range_m);
  r.get("max_incidence_rad", s.max_incidence_rad);
  r.range("min_range_m", s.min_range_m, 0.0, 80.0, "m");
  r.range("max_range_m", s.max_range_m, s.min_range_m, 81.9, "m", true);
  r.range("max_incidence_rad", s.max_incidence_rad, 0.0, std::numbers::pi / 2.0, "rad", true);
  return r.error;
}

// protective_stop: robot: {radius_m, sensor_mount: {x_m, y_m, yaw_rad}}
// (robot_geometry.yaml) and margin_m.
std::string check_protective_stop(const YAML::Node& root, ProtectiveStopConfig& p) {
  Reader r(root, "protective_stop", {"robot", "margin_m"});
  r.get("margin_m", p.margin_m);
  r.range("margin_m", p.margin_m, 0.0, 1.0, "m");
  if (!r.error.empty()) return r.error;
  YAML::Node geometry(YAML::NodeType::Map);
  geometry["protective_stop.robot"] = root["protective_stop"]["robot"];
  Reader g(geometry, "protective_stop.robot", {"radius_m", "sensor_mount"});
  g.get("radius_m", p.robot_radius_m);
  g.range("radius_m", p.robot_radius_m, 0.0, 5.0, "m", true);
  if (!g.error.empty()) return g.error;
  YAML::Node mount(YAML::NodeType::Map);
  mount["protective_stop.robot.sensor_mount"] = root["protective_stop"]["robot"]["sensor_mount"];
  Reader m(mount, "protective_stop.robot.sensor_mount", {"x_m", "y_m", "yaw_rad"});
  m.get("x_m", p.sensor_mount.x);
  m.get("y_m", p.sensor_mount.y);
  m.get("yaw_rad", p.sensor_mount.theta);
  m.range("x_m", p.sensor_mount.x, -5.0, 5.0, "m");
  m.range("y_m", p.sensor_mount.y, -5.0, 5.0, "m");
  m.range("yaw_rad", p.sensor_mount.theta, -std::numbers::pi, std::numbers::pi, "rad");
  return m.error;
}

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
  if (!net::SocketAddress::parse(c.link.server_host, c.link.server_port)) {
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
      YAML::Node one(YAML::NodeType::Map);
      one[key] = section;
      yaml_config::merge_into(base_root, one);
    }
    root = base_root;
    dir = inner.parent_path();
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
  Section s;
  try {
    if (!compose_section(root, "sick", dir, s, why)) {
      error = name + ": " + why;
      return std::nullopt;
    }
    auto sick = sensor_server::parse_sick_config(s.text, why);
    if (!sick) {
      error = name + ": " + s.where + ": " + why;
      return std::nullopt;
    }
    c.sick = *sick;

    if (!compose_section(root, "base", dir, s, why)) {
      error = name + ": " + why;
      return std::nullopt;
    }
    if (std::string e = base::parse_base_config(s.text, c.base); !e.empty()) {
      error = name + ": " + s.where + ": " + e;
      return std::nullopt;
    }

    if (!compose_section(root, "link", dir, s, why)) {
      error = name + ": " + why;
      return std::nullopt;
    }
    auto link = link::parse_link_config(s.text, s.dir, why);
    if (!link) {
      error = name + ": " + s.where + ": " + why;
      return std::nullopt;
    }
    c.link = *link;
    if (!compose_section(root, "sensing", dir, s, why)) {
      error = name + ": " + why;
      return std::nullopt;
    }
    YAML::Node sensing(YAML::NodeType::Map);
    sensing["sensing"] = s.node;
    if (std::string e = check_sensing(sensing, c.sensing); !e.empty()) {
      if (s.where != "sensing" && e.starts_with("sensing.")) e = s.where + ": " + e.substr(std::string("sensing.").size());
      error = name + ": " + e;
      return std::nullopt;
    }
    if (std::string e = check_runtime(root, c.runtime); !e.empty()) {
      error = name + ": " + e;
      return std::nullopt;
    }
    if (!compose_section(root, "protective_stop", dir, s, why)) {
      error = name + ": " + why;
      return std::nullopt;
    }
    YAML::Node stop(YAML::NodeType::Map);
    stop["protective_stop"] = s.node;
    if (std::string e = check_protective_stop(stop, c.protective_stop); !e.empty()) {
      if (s.where != "protective_stop" && e.starts_with("protective_stop")) e = s.where + ": " + e;
      error = name + ": " + e;
      return std::nullopt;
    }
  } catch (const YAML::Exception& e) {
    error = name + ": " + e.what();
    return std::nullopt;
  }
  if (std::string e = check_composition(c); !e.empty()) {
    error = name + ": " + e;
    return std::nullopt;
  }
  return c;
}

}  // namespace nbvscout::app
