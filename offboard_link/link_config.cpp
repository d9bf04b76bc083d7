#include "offboard_link/link_config.hpp"

#include <array>

#include "yaml_config/field_table.hpp"

namespace nbvscout::link {

namespace {

using yaml_config::field;
using yaml_config::text_of;
using C = LinkConfig;
using L = LinkClientConfig;
using M = CommandLimits;

constexpr yaml_config::Range kSeconds{0.0, 3600.0, true};
constexpr yaml_config::Range kAny{};

// link.yaml; CommandLimits' own ranges are validate()'s, checked after the read.
constexpr std::array<yaml_config::Field<C>, 20> kFields{
    field<&C::server_host>("link.server_host", "", kAny, "the base's numeric IPv4/IPv6 address"),
    field<&C::server_port>("link.server_port", "", {1, 65535}, "TCP port the base listens on"),
    field<&C::listen_host>("link.listen_host", "", kAny, "address the base binds"),
    field<&C::key_file>("link.key_file", "", kAny, "pre-shared key, 64 hex digits (relative: to the YAML file)"),
    field<&C::client, &L::connect_timeout>("link.connect_timeout_s", "s", kSeconds, "TCP connect deadline"),
    field<&C::client, &L::handshake_timeout>("link.handshake_timeout_s", "s", kSeconds, "Hello exchange deadline"),
    field<&C::client, &L::rx_timeout>("link.rx_timeout_s", "s", kSeconds, "silence before drop and reconnect"),
    field<&C::client, &L::status_period>("link.status_period_s", "s", kSeconds, "robot Status heartbeat period"),
    field<&C::client, &L::backoff_initial>("link.backoff_initial_s", "s", kSeconds, "first reconnect delay"),
    field<&C::client, &L::backoff_max>("link.backoff_max_s", "s", kSeconds, "longest reconnect delay"),
    field<&C::ring_models>("link.resend_ring_models", "", {1, static_cast<double>(kMaxRingRecords)},
                           "unacknowledged LocalModels kept onboard"),
    field<&C::ring_bytes>("link.resend_ring_bytes", "B",
                          {static_cast<double>(kMaxFrameBytes), static_cast<double>(kMaxRingBytes)},
                          "bytes of the resend ring"),
    field<&C::client, &L::limits, &M::max_speed_m_s>("limits.max_speed_m_s", "m/s", kAny, "command clamp"),
    field<&C::client, &L::limits, &M::max_accel_m_s2>("limits.max_accel_m_s2", "m/s^2", kAny, "command clamp"),
    field<&C::client, &L::limits, &M::max_turn_rate_rad_s>("limits.max_turn_rate_rad_s", "rad/s", kAny,
                                                           "command clamp"),
    field<&C::client, &L::limits, &M::max_turn_accel_rad_s2>("limits.max_turn_accel_rad_s2", "rad/s^2", kAny,
                                                             "command clamp"),
    field<&C::client, &L::limits, &M::max_rotate_angle_rad>("limits.max_rotate_angle_rad", "rad", kAny,
                                                            "command clamp"),
    field<&C::client, &L::limits, &M::max_batch>("limits.max_batch", "", {1, 65535}, "scans per batch request"),
    field<&C::client, &L::limits, &M::max_averaging>("limits.max_averaging", "", {1, 255}, "LMS mean mode, scans per mean"),
    field<&C::client, &L::motion_timeout>("limits.motion_timeout_s", "s", kSeconds,
                                          "no valid motion command for this long: the base stops"),
};

std::string parse(const YAML::Node& root, const std::filesystem::path& base_dir, LinkConfig& c) {
  if (std::string e = yaml_config::read_table<C>(root, kFields, c, "", yaml_config::Presence::kRequired); !e.empty()) {
    return e;
  }
  LinkClientConfig& cl = c.client;
  const CommandLimits& lim = cl.limits;
  if (const LimitsError e = validate(lim); e != LimitsError::kOk) {
    const double got[] = {0.0, lim.max_speed_m_s, lim.max_accel_m_s2, lim.max_turn_rate_rad_s,
                          lim.max_turn_accel_rad_s2, lim.max_rotate_angle_rad, 0.0, 0.0};
    std::string error(describe(e));
    if (e != LimitsError::kBatch && e != LimitsError::kAveraging) error += ", got " + text_of(got[static_cast<std::size_t>(e)]);
    return error;
  }
  if (cl.status_period >= cl.rx_timeout) return "link.status_period_s: must be shorter than link.rx_timeout_s";
  if (cl.backoff_initial > cl.backoff_max) return "link.backoff_initial_s: must not exceed link.backoff_max_s";
  if (c.key_file.is_relative()) c.key_file = base_dir / c.key_file;
  c.server.handshake_timeout = cl.handshake_timeout;
  c.server.rx_timeout = cl.rx_timeout;
  return {};
}

}  // namespace

std::optional<LinkConfig> parse_link_config(const std::string& yaml_text, const std::filesystem::path& base_dir,
                                            std::string& error) {
  LinkConfig c;
  try {
    error = parse(YAML::Load(yaml_text), base_dir, c);
  } catch (const YAML::Exception& e) {
    error = e.what();
  }
  if (!error.empty()) return std::nullopt;
  return c;
}

std::optional<LinkConfig> load_link_config(const std::filesystem::path& path, std::string& error) {
  LinkConfig c;
  try {
    error = parse(YAML::LoadFile(path.string()), path.parent_path(), c);
  } catch (const YAML::Exception& e) {
    error = e.what();
  }
  if (!error.empty()) {
    error = path.string() + ": " + error;
    return std::nullopt;
  }
  return c;
}

void print_link_config(std::ostream& out, const LinkConfig& c, const std::string& prefix,
                       const yaml_config::Origins& origins) {
  yaml_config::print_table<C>(out, kFields, c, prefix, origins);
}

}  // namespace nbvscout::link
