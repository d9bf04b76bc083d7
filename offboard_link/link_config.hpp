// LinkConfig: config/link.yaml, read and validated once at start-up (it
// allocates and uses yaml-cpp; nothing here runs in the loop).
//
// Every key is required and unknown keys are errors, so a typo is an error,
// not a silent default; messages name the key and the value found. The keys,
// units, ranges and docs are one field table (link_config.cpp, read with
// yaml_config/field_table.hpp); the checks across keys follow it as code.
// Relative key_file paths are taken relative to the YAML file. The resend
// ring sizes must fit the compile-time storage (kMaxRingRecords,
// kMaxRingBytes) the onboard program reserves.
//
// Memory: the returned struct (a few strings); load is O(file size).
#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <iosfwd>
#include <optional>
#include <string>

#include "offboard_link/link_client.hpp"
#include "offboard_link/link_server.hpp"
#include "yaml_config/origins.hpp"

namespace nbvscout::link {

inline constexpr std::size_t kMaxRingRecords = 4096;
inline constexpr std::size_t kMaxRingBytes = 4U << 20U;

struct LinkConfig {
  std::string server_host;
  std::uint16_t server_port = 0;
  std::string listen_host;
  std::filesystem::path key_file;
  std::size_t ring_models = 0;
  std::size_t ring_bytes = 0;
  LinkClientConfig client;
  LinkServerConfig server;
};

// Returns the configuration, or nullopt with `error` naming the file, the
// key and what is wrong.
[[nodiscard]] std::optional<LinkConfig> load_link_config(const std::filesystem::path& path, std::string& error);
// The same from YAML text (e.g. a section of config/robot.yaml); relative
// key_file paths are taken relative to `base_dir`; `error` carries no file name.
[[nodiscard]] std::optional<LinkConfig> parse_link_config(const std::string& yaml_text,
                                                          const std::filesystem::path& base_dir, std::string& error);

// Every field, one line each with its unit and the file it came from
// (`origins`, relative to the section), keys prefixed by `prefix`.
void print_link_config(std::ostream& out, const LinkConfig& c, const std::string& prefix,
                       const yaml_config::Origins& origins);

}  // namespace nbvscout::link
