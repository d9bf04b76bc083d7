#include "offboard/layout/layout_config.hpp"

#include <yaml-cpp/yaml.h>

#include <cstdint>
#include <limits>
#include <type_traits>
#include <variant>
#include <vector>

#include "yaml_config/compose.hpp"

namespace nbvscout::layout {

namespace {

using Field = std::variant<double*, std::uint16_t*, std::uint32_t*, std::uint64_t*, bool*>;

struct Key {
  const char* name;
  Field field;
};

struct Section {
  const char* name;
  std::vector<Key> keys;
};

// The one table of every configurable field, for reading and for dumping.
std::vector<Section> sections(LayoutConfig& c) {
  LayoutParams& p = c.layout;
  return {
      {"sensing",
       {{"fov_rad", &p.sensing.fov_rad},
        {"min_range_m", &p.sensing.min_range_m},
        {"max_range_m", &p.sensing.max_range_m},
        {"max_incidence_rad", &p.sensing.max_incidence_rad}}},
      {"local_model",
       {{"free_curve_step_rad", &p.local.free_curve_step_rad},
        {"min_valid_beams", &p.local.min_valid_beams},
        {"real_end_jump_m", &p.local.real_end_jump_m},
        {"real_end_max_spacing_m", &p.local.real_end_max_spacing_m},
        {"small_object_max_size_m", &p.local.small_object_max_size_m},
        {"small_object_min_depth_m", &p.local.small_object_min_depth_m},
        {"small_object_search_beams", &p.local.small_object_search_beams},
        {"small_object_join_m", &p.local.small_object_join_m},
        {"clear_radius_m", &p.local.clear_radius_m}}},
      {"alignment",
       {{"recent_views", &p.align.recent_views},
        {"nearby_views", &p.align.nearby_views},
        {"min_segment_length_m", &p.align.min_segment_length_m},
        {"max_match_range_m", &p.align.max_match_range_m},
        {"samples", &p.align.samples},
        {"single_segments", &p.align.single_segments},
        {"max_hypotheses", &p.align.max_hypotheses},
        {"seed", &p.align.seed},
        {"min_pair_angle_rad", &p.align.min_pair_angle_rad},
        {"pair_angle_tol_rad", &p.align.pair_angle_tol_rad},
        {"rotation_gate_rad", &p.align.rotation_gate_rad},
        {"translation_gate_m", &p.align.translation_gate_m},
        {"prior_rotation_sigma_rad", &p.align.prior_rotation_sigma_rad},
        {"prior_translation_sigma_m", &p.align.prior_translation_sigma_m},
        {"prior_weight_m", &p.align.prior_weight_m},
        {"keep_hypotheses", &p.align.keep_hypotheses},
        {"refine_iterations", &p.align.refine_iterations},
        {"point_iterations", &p.align.point_iterations},
        {"coarse_match_distance_m", &p.align.coarse_match_distance_m},
        {"match_distance_m", &p.align.match_distance_m},
        {"match_angle_rad", &p.align.match_angle_rad},
        {"min_matched_length_m", &p.align.min_matched_length_m},
        {"min_quality", &p.align.min_quality},
        {"max_rms_m", &p.align.max_rms_m},
        {"min_along_information_m", &p.align.min_along_information_m},
        {"endpoint_gate_m", &p.align.endpoint_gate_m},
        {"use_endpoints", &p.align.use_endpoints},
        {"merge_unreliable", &p.align.merge_unreliable}}},
      {"merge",
       {{"solid_fuse_tolerance_m", &p.merge.solid_fuse_tolerance_m},
        {"free_fuse_tolerance_m", &p.merge.free_fuse_tolerance_m},
        {"min_ring_area_m2", &p.merge.min_ring_area_m2},
        {"transient_margin_m", &p.merge.transient_margin_m},
        {"transient_min_length_m", &p.merge.transient_min_length_m},
        {"small_object_merge_radius_m", &p.merge.small_object_merge_radius_m}}},
      {"termination", {{"max_free_edge_m", &p.termination.max_free_edge_m}}},
      {"robot", {{"radius_m", &p.robot_radius_m}}},
      {"fit",
       {{"epsilon_m", &c.fit.epsilon_m},
        {"breakpoint_lambda_rad", &c.fit.breakpoint_lambda_rad},
        {"range_sigma_m", &c.fit.range_sigma_m},
        {"max_gap_beams", &c.fit.max_gap_beams},
        {"min_cluster_points", &c.fit.min_cluster_points},
        {"refine_vertices", &c.fit.refine_vertices}}},
  };
}

// Reads one value into its field; false if it is out of the field's range.
bool read_value(const YAML::Node& value, const Field& field) {
  return std::visit(
      [&](auto* target) {
        using T = std::remove_pointer_t<decltype(target)>;
        if constexpr (std::is_same_v<T, bool> || std::is_same_v<T, double>) {
          *target = value.as<T>();
        } else {
          const auto v = value.as<long long>();
          if (v < 0 || static_cast<unsigned long long>(v) > std::numeric_limits<T>::max()) return false;
          *target = static_cast<T>(v);
        }
        return true;
      },
      field);
}

}  // namespace

std::optional<LayoutConfig> parse_layout_config(std::string_view yaml, std::string& error) {
  LayoutConfig c;
  const std::vector<Section> table = sections(c);
  try {
    const YAML::Node root = YAML::Load(std::string(yaml));
    if (root && !root.IsNull() && !root.IsMap()) {
      error = "the configuration must be a mapping";
      return std::nullopt;
    }
    for (const auto& item : root) {
      const std::string name = item.first.as<std::string>();
      const Section* section = nullptr;
      for (const Section& s : table) {
        if (name == s.name) section = &s;
      }
      if (section == nullptr) {
        error = name + ": unknown section";
        return std::nullopt;
      }
      if (!item.second.IsMap()) {
        error = name + ": expected a mapping";
        return std::nullopt;
      }
      for (const auto& entry : item.second) {
        const std::string key = entry.first.as<std::string>();
        const Key* k = nullptr;
        for (const Key& candidate : section->keys) {
          if (key == candidate.name) k = &candidate;
        }
        if (k == nullptr) {
          error = name + "." + key + ": unknown key";
          return std::nullopt;
        }
        if (!entry.second.IsScalar()) {
          error = name + "." + key + ": expected a value";
          return std::nullopt;
        }
        try {
          if (!read_value(entry.second, k->field)) {
            error = name + "." + key + ": out of range";
            return std::nullopt;
          }
        } catch (const YAML::BadConversion&) {
          error = name + "." + key + ": '" + entry.second.Scalar() + "' is not a valid value";
          return std::nullopt;
        }
      }
    }
  } catch (const YAML::Exception& e) {
    error = std::string("YAML: ") + e.what();
    return std::nullopt;
  }
  if (const std::string_view e = validate(c.layout); !e.empty()) {
    error = std::string(e);
    return std::nullopt;
  }
  if (const fit::ParamError e = fit::validate(c.fit); e != fit::ParamError::kOk) {
    error = std::string("fit: ") + std::string(fit::describe(e));
    return std::nullopt;
  }
  return c;
}

std::optional<LayoutConfig> load_layout_config(const std::filesystem::path& path, std::string& error) {
  const std::optional<YAML::Node> root = yaml_config::load_composed(path, error);
  if (!root) return std::nullopt;
  std::optional<LayoutConfig> c = parse_layout_config(yaml_config::emit(*root), error);
  if (!c) error = path.string() + ": " + error;
  return c;
}

std::string dump_layout_config(const LayoutConfig& config) {
  LayoutConfig copy = config;
  YAML::Emitter out;
  out.SetDoublePrecision(17);
  out << YAML::BeginMap;
  for (const Section& s : sections(copy)) {
    out << YAML::Key << s.name << YAML::Value << YAML::BeginMap;
    for (const Key& k : s.keys) {
      out << YAML::Key << k.name << YAML::Value;
      std::visit(
          [&](auto* v) {
            using T = std::remove_pointer_t<decltype(v)>;
            if constexpr (std::is_same_v<T, bool> || std::is_same_v<T, double>) {
              out << *v;
            } else {
              out << static_cast<unsigned long long>(*v);
            }
          },
          k.field);
    }
    out << YAML::EndMap;
  }
  out << YAML::EndMap;
  return std::string(out.c_str()) + "\n";
}

}  // namespace nbvscout::layout
