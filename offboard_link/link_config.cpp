#include "offboard_link/link_config.hpp"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <initializer_list>
#include <string_view>

#include "yaml_config/compose.hpp"

namespace nbvscout::link {

namespace {

// Reads section.key as T; false with `error` set if missing or malformed.
template <typename T>
bool read(const YAML::Node& root, const char* section, const char* key, T& out, std::string& error) {
  const YAML::Node node = root[section][key];
  if (!node) {
    error = std::string(section) + "." + key + " is missing";
    return false;
  }
  try {
    out = node.as<T>();
  } catch (const YAML::Exception& e) {
    error = std::string(section) + "." + key + ": " + e.what();
    return false;
  }
  return true;
}

using yaml_config::text_of;

// False with `error` set if `section` holds a key not in `keys`.
bool known(const YAML::Node& root, const char* section, std::initializer_list<std::string_view> keys,
           std::string& error) {
  const YAML::Node node = root[section];
  if (!node) return true;
  if (!node.IsMap()) {
    error = std::string(section) + " must be a mapping";
    return false;
  }
  for (const auto& kv : node) {
    const std::string key = kv.first.as<std::string>();
    bool ok = false;
    for (const std::string_view k : keys) ok = ok || key == k;
    if (!ok) {
      error = std::string(section) + "." + key + ": unknown key";
      return false;
    }
  }
  return true;
}

bool read_seconds(const YAML::Node& root, const char* section, const char* key, Duration& out, std::string& error) {
  double s = 0.0;
  if (!read(root, section, key, s, error)) return false;
  if (!std::isfinite(s) || s <= 0.0 || s > 3600.0) {
    error = std::string(section) + "." + key + " must be in (0, 3600] seconds, got " + text_of(s);
    return false;
  }
  out = seconds(s);
  return true;
}

bool parse(const YAML::Node& root, const std::filesystem::path& base_dir, LinkConfig& c, std::string& error) {
  if (!root.IsMap()) {
    error = "the document must be a mapping with link: and limits:";
    return false;
  }
  for (const auto& kv : root) {
    const std::string key = kv.first.as<std::string>();
    if (key != "link" && key != "limits") {
      error = key + ": unknown section";
      return false;
    }
  }
  if (!known(root, "link",
             {"server_host", "server_port", "listen_host", "key_file", "connect_timeout_s", "handshake_timeout_s",
              "rx_timeout_s", "status_period_s", "backoff_initial_s", "backoff_max_s", "resend_ring_models",
              "resend_ring_bytes"},
             error) ||
      !known(root, "limits",
             {"max_speed_m_s", "max_accel_m_s2", "max_turn_rate_rad_s", "max_turn_accel_rad_s2",
              "max_rotate_angle_rad", "max_batch", "max_averaging", "motion_timeout_s"},
             error)) {
    return false;
  }
  std::string key_file;
  unsigned port = 0;
  unsigned max_batch = 0;
  unsigned max_averaging = 0;
  LinkClientConfig& cl = c.client;
  CommandLimits& lim = cl.limits;
  const bool ok = read(root, "link", "server_host", c.server_host, error) &&
                  read(root, "link", "server_port", port, error) &&
                  read(root, "link", "listen_host", c.listen_host, error) &&
                  read(root, "link", "key_file", key_file, error) &&
                  read_seconds(root, "link", "connect_timeout_s", cl.connect_timeout, error) &&
                  read_seconds(root, "link", "handshake_timeout_s", cl.handshake_timeout, error) &&
                  read_seconds(root, "link", "rx_timeout_s", cl.rx_timeout, error) &&
                  read_seconds(root, "link", "status_period_s", cl.status_period, error) &&
                  read_seconds(root, "link", "backoff_initial_s", cl.backoff_initial, error) &&
                  read_seconds(root, "link", "backoff_max_s", cl.backoff_max, error) &&
                  read(root, "link", "resend_ring_models", c.ring_models, error) &&
                  read(root, "link", "resend_ring_bytes", c.ring_bytes, error) &&
                  read(root, "limits", "max_speed_m_s", lim.max_speed_m_s, error) &&
                  read(root, "limits", "max_accel_m_s2", lim.max_accel_m_s2, error) &&
                  read(root, "limits", "max_turn_rate_rad_s", lim.max_turn_rate_rad_s, error) &&
                  read(root, "limits", "max_turn_accel_rad_s2", lim.max_turn_accel_rad_s2, error) &&
                  read(root, "limits", "max_rotate_angle_rad", lim.max_rotate_angle_rad, error) &&
                  read(root, "limits", "max_batch", max_batch, error) &&
                  read(root, "limits", "max_averaging", max_averaging, error) &&
                  read_seconds(root, "limits", "motion_timeout_s", cl.motion_timeout, error);
  if (!ok) return false;
  if (port == 0 || port > 65535) {
    error = "link.server_port must be in 1..65535, got " + std::to_string(port);
    return false;
  }
  c.server_port = static_cast<std::uint16_t>(port);
  if (max_batch == 0 || max_batch > 65535 || max_averaging == 0 || max_averaging > 255) {
    error = "limits.max_batch must be in 1..65535 and limits.max_averaging in 1..255, got " +
            std::to_string(max_batch) + " and " + std::to_string(max_averaging);
    return false;
  }
  lim.max_batch = static_cast<std::uint16_t>(max_batch);
  lim.max_averaging = static_cast<std::uint8_t>(max_averaging);
  if (const LimitsError e = validate(lim); e != LimitsError::kOk) {
    const double got[] = {0.0, lim.max_speed_m_s, lim.max_accel_m_s2, lim.max_turn_rate_rad_s,
                          lim.max_turn_accel_rad_s2, lim.max_rotate_angle_rad, 0.0, 0.0};
    error = std::string(describe(e));
    if (e != LimitsError::kBatch && e != LimitsError::kAveraging) error += ", got " + text_of(got[static_cast<std::size_t>(e)]);
    return false;
  }
  if (c.ring_models == 0 || c.ring_models > kMaxRingRecords || c.ring_bytes < kMaxFrameBytes ||
      c.ring_bytes > kMaxRingBytes) {
    error = "link.resend_ring_models must be in 1.." + std::to_string(kMaxRingRecords) +
            " and link.resend_ring_bytes in " + std::to_string(kMaxFrameBytes) + ".." + std::to_string(kMaxRingBytes) +
            ", got " + std::to_string(c.ring_models) + " and " + std::to_string(c.ring_bytes);
    return false;
  }
  if (cl.status_period >= cl.rx_timeout) {
    error = "link.status_period_s must be shorter than link.rx_timeout_s";
    return false;
  }
  if (cl.backoff_initial > cl.backoff_max) {
    error = "link.backoff_initial_s must not exceed link.backoff_max_s";
    return false;
  }
  c.key_file = key_file;
  if (c.key_file.is_relative()) c.key_file = base_dir / c.key_file;
  c.server.handshake_timeout = cl.handshake_timeout;
  c.server.rx_timeout = cl.rx_timeout;
  return true;
}

}  // namespace

std::optional<LinkConfig> parse_link_config(const std::string& yaml_text, const std::filesystem::path& base_dir,
                                            std::string& error) {
  YAML::Node root;
  try {
    root = YAML::Load(yaml_text);
  } catch (const YAML::Exception& e) {
    error = e.what();
    return std::nullopt;
  }
  LinkConfig c;
  if (!parse(root, base_dir, c, error)) return std::nullopt;
  return c;
}

std::optional<LinkConfig> load_link_config(const std::filesystem::path& path, std::string& error) {
  YAML::Node root;
  try {
    root = YAML::LoadFile(path.string());
  } catch (const YAML::Exception& e) {
    error = path.string() + ": " + e.what();
    return std::nullopt;
  }
  LinkConfig c;
  std::string why;
  if (!parse(root, path.parent_path(), c, why)) {
    error = path.string() + ": " + why;
    return std::nullopt;
  }
  return c;
}

}  // namespace nbvscout::link
