#include "sim/hil/sim_config.hpp"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <type_traits>

#include "yaml_config/compose.hpp"

namespace nbvscout::hil {

namespace {

class Reader {
 public:
  Reader(const YAML::Node& root, const std::filesystem::path& path, std::string& error)
      : root_(root), path_(path), error_(error) {}

  // Reads root[a][b] (and [c] when given) into `out`.
  template <typename T>
  bool get(T& out, const char* a, const char* b, const char* c = nullptr) {
    // Fresh nodes only: assigning one yaml-cpp node to another rebinds the tree.
    const auto child = [](const YAML::Node& parent, const char* key) {
      return parent && parent.IsMap() ? parent[key] : YAML::Node(YAML::NodeType::Undefined);
    };
    std::string name = std::string(a) + "." + b + (c != nullptr ? std::string(".") + c : std::string());
    const YAML::Node level2 = child(root_[a], b);
    const YAML::Node node = c != nullptr ? child(level2, c) : level2;
    if (!node || node.IsNull() || node.IsMap() || node.IsSequence()) {
      error_ = path_.string() + ": " + name + ": missing";
      return false;
    }
    try {
      out = node.as<T>();
    } catch (const YAML::Exception& e) {
      error_ = path_.string() + ": " + name + ": malformed: " + e.what();
      return false;
    }
    if constexpr (std::is_floating_point_v<T>) {
      if (!std::isfinite(out)) {
        error_ = path_.string() + ": " + name + ": must be finite";
        return false;
      }
    }
    return true;
  }

  bool fail(const std::string& what) {
    error_ = path_.string() + ": " + what;
    return false;
  }

 private:
  const YAML::Node& root_;
  const std::filesystem::path& path_;
  std::string& error_;
};

}  // namespace

std::optional<SimConfig> load_sim_config(const std::filesystem::path& path, std::string& error) {
  auto world = world::load_world_config(path, error);
  if (!world) return std::nullopt;
  const std::optional<YAML::Node> composed = yaml_config::load_composed(path, error);
  if (!composed) return std::nullopt;
  const YAML::Node root = *composed;
  SimConfig c;
  c.world = *world;
  Reader r(root, path, error);
  unsigned left_id = 0;
  unsigned right_id = 0;
  std::string sick_config;
  std::string base_config;
  const bool ok =
      r.get(left_id, "drives", "left", "node_id") && r.get(c.robot.left.inverted, "drives", "left", "inverted") &&
      r.get(right_id, "drives", "right", "node_id") && r.get(c.robot.right.inverted, "drives", "right", "inverted") &&
      r.get(c.slip_left, "drives", "slip_left") && r.get(c.slip_right, "drives", "slip_right") &&
      r.get(c.encoder_noise_counts, "drives", "encoder_noise_counts") && r.get(c.drive_seed, "drives", "seed") &&
      r.get(c.robot.wheel_radius_m, "kinematics", "wheel_radius_m") &&
      r.get(c.robot.track_width_m, "kinematics", "track_width_m") &&
      r.get(c.robot.counts_per_rev, "kinematics", "encoder_counts_per_rev") &&
      r.get(c.robot.gear_ratio, "kinematics", "gear_ratio") && r.get(c.lms_power_on_baud, "lms", "power_on_baud") &&
      r.get(c.lms_eeprom_write_s, "lms", "eeprom_write_s") && r.get(c.lms_replug_after_s, "lms", "replug_after_s") &&
      r.get(sick_config, "onboard", "sick_config") && r.get(base_config, "onboard", "base_config") &&
      r.get(c.report_period_s, "periods", "report_s") && r.get(c.drive_step_s, "periods", "drive_step_s");
  if (!ok) return std::nullopt;
  if (left_id < 1 || left_id > 127 || right_id < 1 || right_id > 127 || left_id == right_id) {
    r.fail("drives.left.node_id and drives.right.node_id must be distinct CANopen node ids 1..127");
    return std::nullopt;
  }
  c.robot.left.node_id = static_cast<std::uint8_t>(left_id);
  c.robot.right.node_id = static_cast<std::uint8_t>(right_id);
  // The master's id must differ from the drives' for validate(); it is the
  // controller's business, so any free id does.
  for (std::uint8_t id = 127; id > 0; --id) {
    if (id != c.robot.left.node_id && id != c.robot.right.node_id) {
      c.robot.master_node_id = id;
      break;
    }
  }
  if (const base::ConfigError e = base::validate(c.robot); e != base::ConfigError::kOk) {
    r.fail(std::string(base::describe(e)));
    return std::nullopt;
  }
  if (!(c.slip_left >= 0.0 && c.slip_left < 1.0 && c.slip_right >= 0.0 && c.slip_right < 1.0)) {
    r.fail("drives.slip_left and drives.slip_right must be in [0, 1)");
    return std::nullopt;
  }
  if (!(c.encoder_noise_counts >= 0.0)) {
    r.fail("drives.encoder_noise_counts must be >= 0 counts");
    return std::nullopt;
  }
  if (c.lms_power_on_baud != 9600 && c.lms_power_on_baud != 38400 && c.lms_power_on_baud != 500000) {
    r.fail("lms.power_on_baud must be 9600, 38400 or 500000 baud");
    return std::nullopt;
  }
  if (!(c.lms_eeprom_write_s >= 0.0 && c.lms_eeprom_write_s <= 10.0) ||
      !(c.lms_replug_after_s > 0.0 && c.lms_replug_after_s <= 3600.0)) {
    r.fail("lms.eeprom_write_s must be in [0, 10] s and lms.replug_after_s in (0, 3600] s");
    return std::nullopt;
  }
  if (!(c.report_period_s >= 0.001 && c.report_period_s <= 60.0) ||
      !(c.drive_step_s >= 0.0001 && c.drive_step_s <= 0.01)) {
    r.fail("periods.report_s must be in [0.001, 60] s and periods.drive_step_s in [0.0001, 0.01] s");
    return std::nullopt;
  }
  const auto relative = [&](const std::string& p) {
    const std::filesystem::path file(p);
    return file.is_absolute() ? file : path.parent_path() / file;
  };
  c.sick_config = relative(sick_config);
  c.base_config = relative(base_config);
  return c;
}

}  // namespace nbvscout::hil
