#include "onboard/sensor_server/sick_config.hpp"

#include <yaml-cpp/yaml.h>

#include <charconv>
#include <cmath>

namespace nbvscout::sensor_server {

namespace {

template <typename T>
void read(const YAML::Node& node, const char* key, T& out) {
  if (node && node[key]) out = node[key].as<T>();
}

}  // namespace

std::optional<StartMode> parse_mode(const std::string& text) {
  if (text == "continuous") return StartMode{Mode::kContinuous, 0};
  const auto colon = text.find(':');
  if (colon == std::string::npos) return std::nullopt;
  const std::string kind = text.substr(0, colon);
  unsigned value = 0;
  const char* begin = text.data() + colon + 1;
  const char* end = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(begin, end, value);
  if (ec != std::errc() || ptr != end || value > 65535) return std::nullopt;
  const auto v = static_cast<std::uint16_t>(value);
  if (kind == "rate") return StartMode{Mode::kRate, v};
  if (kind == "batch") return StartMode{Mode::kBatch, v};
  if (kind == "mean") return StartMode{Mode::kMean, v};
  return std::nullopt;
}

ServerStatus apply(const StartMode& m, SickSensorServer& server) noexcept {
  switch (m.mode) {
    case Mode::kContinuous:
      return server.set_continuous();
    case Mode::kRate:
      return server.set_rate(m.value);
    case Mode::kBatch:
      return server.request_batch(m.value);
    case Mode::kMean:
      return m.value > 250 ? ServerStatus::kBadMean : server.set_mean(static_cast<std::uint8_t>(m.value));
  }
  return ServerStatus::kBadRate;
}

std::optional<SickConfig> load_sick_config(const std::string& path, std::string& error) {
  SickConfig c;
  try {
    const YAML::Node root = YAML::LoadFile(path);
    const YAML::Node sick = root["sick"];
    if (!sick) {
      error = path + ": no 'sick' section";
      return std::nullopt;
    }
    read(sick, "device", c.driver.device);
    sick::SessionConfig& s = c.driver.session;
    read(sick, "baud", s.target_baud);
    if (sick["probe_bauds"]) {
      const YAML::Node list = sick["probe_bauds"];
      if (!list.IsSequence() || list.size() != 3) {
        error = path + ": sick.probe_bauds must list 3 rates";
        return std::nullopt;
      }
      for (std::size_t i = 0; i < 3; ++i) s.probe_bauds[i] = list[i].as<std::uint32_t>();
    }
    read(sick, "angle_deg", s.angle_deg);
    double resolution_deg = static_cast<double>(s.resolution_cdeg) / 100.0;
    read(sick, "resolution_deg", resolution_deg);
    s.resolution_cdeg = static_cast<std::uint16_t>(std::lround(resolution_deg * 100.0));
    read(sick, "reply_timeout_s", s.reply_timeout_s);
    read(sick, "config_write_timeout_s", s.config_write_timeout_s);
    int retries = s.max_retries;  // yaml-cpp would read a uint8_t as a character
    read(sick, "max_retries", retries);
    if (retries < 0 || retries > 10) {
      error = path + ": sick.max_retries must be 0..10";
      return std::nullopt;
    }
    s.max_retries = static_cast<std::uint8_t>(retries);
    read(sick, "baud_settle_s", s.baud_settle_s);
    read(sick, "reopen_interval_s", s.reopen_interval_s);
    read(sick, "nodata_periods", s.nodata_periods);
    read(sick, "nodata_restart_s", s.nodata_restart_s);
    read(sick, "fault_retry_s", s.fault_retry_s);
    read(sick, "frame_gap_s", c.driver.frame_gap_s);
    const YAML::Node fit = root["fit"];
    read(fit, "epsilon_m", c.server.fit.epsilon_m);
    read(fit, "breakpoint_lambda_rad", c.server.fit.breakpoint_lambda_rad);
    read(fit, "range_sigma_m", c.server.fit.range_sigma_m);
    read(fit, "max_gap_beams", c.server.fit.max_gap_beams);
    read(fit, "min_cluster_points", c.server.fit.min_cluster_points);
    read(fit, "refine_vertices", c.server.fit.refine_vertices);
    const YAML::Node server = root["server"];
    read(server, "fit_polylines", c.server.fit_polylines);
    read(server, "rate_tolerance_s", c.server.rate_tolerance_s);
    std::string mode = "continuous";
    read(server, "mode", mode);
    const auto start = parse_mode(mode);
    if (!start) {
      error = path + ": server.mode must be continuous, rate:N, batch:N or mean:N, not '" + mode + "'";
      return std::nullopt;
    }
    c.start = *start;
  } catch (const YAML::Exception& e) {
    error = path + ": " + e.what();
    return std::nullopt;
  }
  if (c.driver.device.empty()) {
    error = path + ": sick.device is required";
    return std::nullopt;
  }
  if (const auto e = sick::validate(c.driver.session); e != sick::SessionConfigError::kOk) {
    error = path + ": " + sick::describe(e);
    return std::nullopt;
  }
  if (const auto e = fit::validate(c.server.fit); e != fit::ParamError::kOk) {
    error = path + ": " + std::string(fit::describe(e));
    return std::nullopt;
  }
  return c;
}

}  // namespace nbvscout::sensor_server
