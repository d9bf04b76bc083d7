#include "offboard/layout/layout_config.hpp"

#include <yaml-cpp/yaml.h>

#include <cstdint>
#include <fstream>
#include <limits>
#include <sstream>
#include <variant>
#include <vector>

namespace nbvscout::layout {

namespace {

using Field = std::variant<double*, std::uint16_t*, std::uint32_t*, std::uint64_t*, bool*>;

struct Key {
  const char* name;
  Field field;
};

// Reads one mapping section; returns false with `error` set on a bad key or value.
bool read_section(const YAML::Node& node, const std::string& section, const std::vector<Key>& keys,
                  std::string& error) {
  if (!node) return true;
  if (!node.IsMap()) {
    error = section + ": expected a mapping";
    return false;
  }
  for (const auto& item : node) {
    const std::string name = item.first.as<std::string>();
    const Key* key = nullptr;
    for (const Key& k : keys) {
      if (name == k.name) key = &k;
    }
    if (key == nullptr) {
      error = section + "." + name + ": unknown key";
      return false;
    }
    const YAML::Node& value = item.second;
    const bool ok = std::visit(
        [&](auto* target) {
          using T = std::remove_pointer_t<decltype(target)>;
          if constexpr (std::is_same_v<T, bool>) {
            *target = value.as<bool>();
          } else if constexpr (std::is_same_v<T, double>) {
            *target = value.as<double>();
          } else {
            const auto v = value.as<long long>();
            if (v < 0 || static_cast<unsigned long long>(v) > std::numeric_limits<T>::max()) return false;
            *target = static_cast<T>(v);
          }
          return true;
        },
        key->field);
    if (!ok) {
      error = section + "." + name + ": out of range";
      return false;
    }
  }
  return true;
}

}  // namespace

std::optional<LayoutConfig> parse_layout_config(std::string_view yaml, std::string& error) {
  LayoutConfig c;
  LayoutParams& p = c.layout;
  try {
    const YAML::Node root = YAML::Load(std::string(yaml));
    if (root && !root.IsNull() && !root.IsMap()) {
      error = "the configuration must be a mapping";
      return std::nullopt;
    }
    for (const auto& item : root) {
      const std::string name = item.first.as<std::string>();
      static const char* const kSections[] = {"sensing", "local_model", "alignment", "merge",
                                              "termination", "robot", "fit"};
      bool known = false;
      for (const char* s : kSections) known = known || name == s;
      if (!known) {
        error = name + ": unknown section";
        return std::nullopt;
      }
    }
    const bool ok =
        read_section(root["sensing"], "sensing",
                     {{"fov_rad", &p.sensing.fov_rad},
                      {"min_range_m", &p.sensing.min_range_m},
                      {"max_range_m", &p.sensing.max_range_m},
                      {"max_incidence_rad", &p.sensing.max_incidence_rad}},
                     error) &&
        read_section(root["local_model"], "local_model",
                     {{"free_curve_step_rad", &p.local.free_curve_step_rad},
                      {"min_valid_beams", &p.local.min_valid_beams},
                      {"real_end_jump_m", &p.local.real_end_jump_m},
                      {"real_end_max_spacing_m", &p.local.real_end_max_spacing_m},
                      {"small_object_max_size_m", &p.local.small_object_max_size_m},
                      {"small_object_min_depth_m", &p.local.small_object_min_depth_m},
                      {"small_object_search_beams", &p.local.small_object_search_beams},
                      {"small_object_join_m", &p.local.small_object_join_m}},
                     error) &&
        read_section(root["alignment"], "alignment",
                     {{"samples", &p.align.samples},
                      {"recent_views", &p.align.recent_views},
                      {"nearby_views", &p.align.nearby_views},
                      {"single_segments", &p.align.single_segments},
                      {"max_hypotheses", &p.align.max_hypotheses},
                      {"max_match_range_m", &p.align.max_match_range_m},
                      {"prior_rotation_sigma_rad", &p.align.prior_rotation_sigma_rad},
                      {"prior_translation_sigma_m", &p.align.prior_translation_sigma_m},
                      {"prior_weight_m", &p.align.prior_weight_m},
                      {"use_endpoints", &p.align.use_endpoints},
                      {"seed", &p.align.seed},
                      {"min_segment_length_m", &p.align.min_segment_length_m},
                      {"min_pair_angle_rad", &p.align.min_pair_angle_rad},
                      {"pair_angle_tol_rad", &p.align.pair_angle_tol_rad},
                      {"rotation_gate_rad", &p.align.rotation_gate_rad},
                      {"translation_gate_m", &p.align.translation_gate_m},
                      {"coarse_match_distance_m", &p.align.coarse_match_distance_m},
                      {"match_distance_m", &p.align.match_distance_m},
                      {"match_angle_rad", &p.align.match_angle_rad},
                      {"refine_iterations", &p.align.refine_iterations},
                      {"point_iterations", &p.align.point_iterations},
                      {"keep_hypotheses", &p.align.keep_hypotheses},
                      {"min_matched_length_m", &p.align.min_matched_length_m},
                      {"min_quality", &p.align.min_quality},
                      {"max_rms_m", &p.align.max_rms_m},
                      {"min_along_information_m", &p.align.min_along_information_m},
                      {"endpoint_gate_m", &p.align.endpoint_gate_m},
                      {"merge_unreliable", &p.align.merge_unreliable}},
                     error) &&
        read_section(root["merge"], "merge",
                     {{"solid_fuse_tolerance_m", &p.merge.solid_fuse_tolerance_m},
                      {"free_fuse_tolerance_m", &p.merge.free_fuse_tolerance_m},
                      {"min_ring_area_m2", &p.merge.min_ring_area_m2},
                      {"transient_margin_m", &p.merge.transient_margin_m},
                      {"transient_min_length_m", &p.merge.transient_min_length_m},
                      {"small_object_merge_radius_m", &p.merge.small_object_merge_radius_m}},
                     error) &&
        read_section(root["termination"], "termination", {{"max_free_edge_m", &p.termination.max_free_edge_m}},
                     error) &&
        read_section(root["robot"], "robot", {{"radius_m", &p.robot_radius_m}}, error) &&
        read_section(root["fit"], "fit",
                     {{"epsilon_m", &c.fit.epsilon_m},
                      {"breakpoint_lambda_rad", &c.fit.breakpoint_lambda_rad},
                      {"range_sigma_m", &c.fit.range_sigma_m},
                      {"max_gap_beams", &c.fit.max_gap_beams},
                      {"min_cluster_points", &c.fit.min_cluster_points},
                      {"refine_vertices", &c.fit.refine_vertices}},
                     error);
    if (!ok) return std::nullopt;
  } catch (const YAML::Exception& e) {
    error = std::string("YAML: ") + e.what();
    return std::nullopt;
  }
  if (const std::string_view e = validate(p); !e.empty()) {
    error = std::string(e);
    return std::nullopt;
  }
  if (fit::validate(c.fit) != fit::ParamError::kOk) {
    error = std::string("fit: ") + std::string(fit::describe(fit::validate(c.fit)));
    return std::nullopt;
  }
  return c;
}

std::optional<LayoutConfig> load_layout_config(const std::filesystem::path& path, std::string& error) {
  std::ifstream in(path);
  if (!in) {
    error = "cannot read " + path.string();
    return std::nullopt;
  }
  std::ostringstream text;
  text << in.rdbuf();
  std::optional<LayoutConfig> c = parse_layout_config(text.str(), error);
  if (!c) error = path.string() + ": " + error;
  return c;
}

}  // namespace nbvscout::layout
