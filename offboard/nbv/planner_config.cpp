#include "offboard/nbv/planner_config.hpp"

#include <yaml-cpp/yaml.h>

#include <cstdint>
#include <limits>
#include <variant>
#include <vector>

#include "yaml_config/compose.hpp"

namespace nbvscout::nbv {

namespace {

using Field = std::variant<double*, std::uint16_t*, std::uint32_t*, std::uint64_t*>;

struct Key {
  const char* name;
  Field field;
};

struct Section {
  const char* name;
  std::vector<Key> keys;
};

std::vector<Section> sections(PlannerParams& p) {
  return {
      {"sensing",
       {{"fov_rad", &p.sensing.fov_rad},
        {"min_range_m", &p.sensing.min_range_m},
        {"max_range_m", &p.sensing.max_range_m},
        {"max_incidence_rad", &p.sensing.max_incidence_rad}}},
      {"candidates",
       {{"samples", &p.candidates.samples},
        {"seed", &p.candidates.seed},
        {"rays", &p.candidates.rays},
        {"min_overlap_m", &p.candidates.min_overlap_m},
        {"min_gain_m", &p.candidates.min_gain_m},
        {"lambda_per_m", &p.candidates.lambda_per_m},
        {"revisit_radius_m", &p.candidates.revisit_radius_m}}},
      {"path",
       {{"robot_radius_m", &p.path.robot_radius_m},
        {"clearance_m", &p.path.clearance_m},
        {"simplify_m", &p.path.simplify_m}}},
      {"termination", {{"max_free_edge_m", &p.max_free_edge_m}}},
      {"frontier",
       {{"min_length_m", &p.frontier.min_length_m},
        {"potential_scale", &p.frontier.potential_scale},
        {"gain_scale", &p.frontier.gain_scale},
        {"blacklist_radius_m", &p.frontier.blacklist_radius_m}}},
      {"exploration",
       {{"max_views", &p.exploration.max_views},
        {"linear_speed_mps", &p.exploration.linear_speed_mps},
        {"angular_speed_radps", &p.exploration.angular_speed_radps},
        {"beams", &p.exploration.beams}}},
  };
}

template <typename T>
bool read_integer(const YAML::Node& n, T* out) {
  const auto v = n.as<long long>();
  if (v < 0 || static_cast<unsigned long long>(v) > std::numeric_limits<T>::max()) return false;
  *out = static_cast<T>(v);
  return true;
}

bool read(const YAML::Node& n, Field f) {
  try {
    if (double* const* d = std::get_if<double*>(&f)) {
      **d = n.as<double>();
      return true;
    }
    if (std::uint16_t* const* u = std::get_if<std::uint16_t*>(&f)) return read_integer(n, *u);
    if (std::uint32_t* const* u = std::get_if<std::uint32_t*>(&f)) return read_integer(n, *u);
    return read_integer(n, std::get<std::uint64_t*>(f));
  } catch (const YAML::Exception&) {
    return false;
  }
}

}  // namespace

std::optional<PlannerParams> parse_planner_config(std::string_view yaml, std::string& error) {
  PlannerParams p;
  YAML::Node root;
  try {
    root = YAML::Load(std::string(yaml));
  } catch (const YAML::Exception& e) {
    error = std::string("YAML: ") + e.what();
    return std::nullopt;
  }
  if (root.IsNull()) return p;
  if (!root.IsMap()) {
    error = "the top level must be a map of sections";
    return std::nullopt;
  }
  std::vector<Section> table = sections(p);
  for (const auto& sec : root) {
    const std::string name = sec.first.as<std::string>();
    Section* s = nullptr;
    for (Section& t : table) {
      if (name == t.name) s = &t;
    }
    if (s == nullptr) {
      error = name + ": unknown section";
      return std::nullopt;
    }
    if (sec.second.IsNull()) continue;
    if (!sec.second.IsMap()) {
      error = name + ": expected a mapping";
      return std::nullopt;
    }
    for (const auto& kv : sec.second) {
      const std::string key = kv.first.as<std::string>();
      const Key* k = nullptr;
      for (const Key& t : s->keys) {
        if (key == t.name) k = &t;
      }
      if (k == nullptr) {
        error = name + "." + key + ": unknown key";
        return std::nullopt;
      }
      if (!kv.second.IsScalar() || !read(kv.second, k->field)) {
        error = name + "." + key + ": must be a number in range";
        return std::nullopt;
      }
    }
  }
  if (const std::string_view e = validate(p); !e.empty()) {
    error = std::string(e);
    return std::nullopt;
  }
  return p;
}

std::optional<PlannerParams> load_planner_config(const std::filesystem::path& path, std::string& error) {
  const std::optional<YAML::Node> root = yaml_config::load_composed(path, error);
  if (!root) return std::nullopt;
  std::optional<PlannerParams> p = parse_planner_config(yaml_config::emit(*root), error);
  if (!p) error = path.string() + ": " + error;
  return p;
}

}  // namespace nbvscout::nbv
