#include "offboard_link/link_config.hpp"

#include <yaml-cpp/yaml.h>

#include <cmath>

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

bool read_seconds(const YAML::Node& root, const char* section, const char* key, Duration& out, std::string& error) {
  double s = 0.0;
  if (!read(root, section, key, s, error)) return false;
  if (!std::isfinite(s) || s <= 0.0 || s > 3600.0) {
    error = std::string(section) + "." + key + " must be in (0, 3600] seconds";
    return false;
  }
  out = seconds(s);
  return true;
}

bool parse(const YAML::Node& root, const std::filesystem::path& path, LinkConfig& c, std::string& error) {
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
    error = "link.server_port must be in 1..65535";
    return false;
  }
  c.server_port = static_cast<std::uint16_t>(port);
  if (max_batch == 0 || max_batch > 65535 || max_averaging == 0 || max_averaging > 255) {
    error = "limits.max_batch must be in 1..65535 and limits.max_averaging in 1..255";
    return false;
  }
  lim.max_batch = static_cast<std::uint16_t>(max_batch);
  lim.max_averaging = static_cast<std::uint8_t>(max_averaging);
  if (const LimitsError e = validate(lim); e != LimitsError::kOk) {
    error = std::string(describe(e));
    return false;
  }
  if (c.ring_models == 0 || c.ring_models > kMaxRingRecords || c.ring_bytes < kMaxFrameBytes ||
      c.ring_bytes > kMaxRingBytes) {
    error = "link.resend_ring_models must be in 1.." + std::to_string(kMaxRingRecords) +
            " and link.resend_ring_bytes in " + std::to_string(kMaxFrameBytes) + ".." + std::to_string(kMaxRingBytes);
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
  if (c.key_file.is_relative()) c.key_file = path.parent_path() / c.key_file;
  c.server.handshake_timeout = cl.handshake_timeout;
  c.server.rx_timeout = cl.rx_timeout;
  return true;
}

}  // namespace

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
  if (!parse(root, path, c, why)) {
    error = path.string() + ": " + why;
    return std::nullopt;
  }
  return c;
}

}  // namespace nbvscout::link
