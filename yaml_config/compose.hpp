// The configuration composer: every config file may name another file in
// place of a mapping, and override any of its keys beside it:
//   base:
//     file: base.yaml          # relative to the file that says it
//     can: {backend: virtual}  # mappings merge key by key, anything else replaces
// An included file may include others in turn (relative to itself); this is
// how one declaration (config/sensing.yaml: r, R, eta, field of view) is
// shared by every program instead of being copied. A `file:` at the top of
// a file composes the whole file. `file: base.yaml#kinematics` takes one
// key path of the file (a.b.c); it may name a scalar
// (`robot_radius_m: {file: robot_geometry.yaml#radius_m}`), which then
// takes no overrides.
//
// The composer records, for every leaf key it merges, the file its value
// came from (Origins: key path -> file); an override beside a `file:` wins
// and is attributed to the file that holds the override. --print-config
// prints it beside each value.
//
// Errors are one line, `FILE: section.key: what is wrong`; a section taken
// from a file is named with it, as in `robot.yaml: base (config/base.yaml): ...`.
// The small helpers every loader needs (text_of, the key check, typed reads)
// live here too, so the loaders agree on messages.
//
// Start-up only: allocates and uses yaml-cpp. O(total size of the files);
// includes nest at most kMaxDepth deep (a cycle is an error, not a hang).
#pragma once

#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <initializer_list>
#include <optional>
#include <string>
#include <string_view>

#include "yaml_config/origins.hpp"

namespace nbvscout::yaml_config {

inline constexpr int kMaxDepth = 16;

// The origins under `prefix`, with the prefix taken off ("" for `prefix` itself).
[[nodiscard]] Origins origins_under(const Origins& all, const std::string& prefix);

// The origins of an override merged at the same level: each of its paths
// replaces that path, everything below it and every ancestor leaf.
void override_origins(Origins& into, const Origins& over);

// Mappings merge key by key; anything else in `over` replaces.
void merge_into(YAML::Node target, const YAML::Node& over);

// Replaces, recursively, every mapping of `node` holding `file:` by that
// file (relative to `dir`) merged with the mapping's other keys. `where` is
// the key path of `node` for messages ("" at the top). `origins`, if given,
// receives where each leaf came from; keys written in `node` itself are
// attributed to `file`.
[[nodiscard]] bool expand_includes(YAML::Node& node, const std::filesystem::path& dir, const std::string& where,
                                   std::string& error, int depth = 0, Origins* origins = nullptr,
                                   const std::string& file = {});

// Loads `path` with every include expanded; on failure `error` is
// "PATH: key: what is wrong".
[[nodiscard]] std::optional<YAML::Node> load_composed(const std::filesystem::path& path, std::string& error,
                                                      Origins* origins = nullptr);

// One section of a composed program file, for its own loader.
struct Section {
  YAML::Node node;               // the merged section (includes expanded)
  std::string text;              // ... as YAML text
  std::filesystem::path dir;     // where its relative paths start
  std::string where;             // "base" or "base (config/base.yaml)", for messages
  Origins origins;               // where each leaf of `node` came from
};

// The section `name` of `root`: inline, or its `file:` merged with the
// overrides beside it. `dir` is where `root` came from, `file` its name
// (for the origins of the keys written in it).
[[nodiscard]] bool compose_section(const YAML::Node& root, const char* name, const std::filesystem::path& dir,
                                   Section& out, std::string& error, const std::string& file = {});

// A number as the messages print it (shortest form, as iostream prints).
[[nodiscard]] std::string text_of(double v);

// The YAML text of a node.
[[nodiscard]] std::string emit(const YAML::Node& node);

// `where: must be a mapping` or `where.key: unknown key` for the first key
// of `node` not in `keys`; "" if all are known.
[[nodiscard]] std::string unknown_key(const YAML::Node& node, const std::string& where,
                                      std::initializer_list<std::string_view> keys);

}  // namespace nbvscout::yaml_config
