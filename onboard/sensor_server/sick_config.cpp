#include "onboard/sensor_server/sick_config.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <initializer_list>
#include <sstream>
#include <string_view>

#include "yaml_config/compose.hpp"

namespace nbvscout::sensor_server {

namespace {

using yaml_config::text_of;

// Reads keys of one section, keeping the first problem as text that names
// the key.
class Reader {
 public:
  // Unknown keys of `node` (a mapping, or absent) are errors.
  void known(const YAML::Node& node, const std::string& where, std::initializer_list<std::string_view> keys) {
    if (!error.empty() || !node || node.IsNull()) return;
    if (!node.IsMap()) {
      error = (where.empty() ? std::string("the document") : where) + ": must be a mapping";
      return;
    }
    for (const auto& kv : node) {
      const std::string key = kv.first.as<std::string>();
      bool ok = false;
      for (const std::string_view k : keys) ok = ok || key == k;
      if (!ok) {
        error = (where.empty() ? "" : where + ".") + key + ": unknown key";
        return;
      }
    }
  }

  template <typename T>
  void get(const YAML::Node& node, const std::string& where, const char* key, T& out) {
    if (!error.empty() || !node || !node.IsMap() || !node[key]) return;
    const YAML::Node v = node[key];
    try {
      out = v.as<T>();
    } catch (const YAML::Exception&) {
      error = where + "." + key + ": expected " + kind<T>() + ", got '" + (v.IsScalar() ? v.Scalar() : "a list or map") + "'";
    }
  }

  void fail(const std::string& key, const std::string& what) {
    if (error.empty()) error = key + ": " + what;
  }

  std::string error;

 private:
  template <typename T>
  static const char* kind() {
    if constexpr (std::is_same_v<T, bool>) {
      return "true or false";
    } else if constexpr (std::is_same_v<T, std::string>) {
      return "text";
    } else if constexpr (std::is_integral_v<T>) {
      return "a whole number";
    } else {
      return "a number";
    }
  }
};

void check_baud(Reader& r, const std::string& key, std::uint32_t baud) {
  if (sick::baud_mode_byte(baud) == 0) {
    r.fail(key, "must be 9600, 38400 or 500000 baud, got " + std::to_string(baud));
  }
}

void check_positive(Reader& r, const char* key, double v, bool zero_ok = false) {
  if (!std::isfinite(v) || v < 0.0 || (!zero_ok && v == 0.0)) {
    r.fail(std::string("sick.") + key, std::string(zero_ok ? "must be >= 0" : "must be > 0") + " s, got " + text_of(v));
  }
}

std::string fit_value(fit::ParamError e, const fit::FitParams& p) {
  switch (e) {
    case fit::ParamError::kEpsilon:
      return text_of(p.epsilon_m);
    case fit::ParamError::kLambda:
      return text_of(p.breakpoint_lambda_rad);
    case fit::ParamError::kSigma:
      return text_of(p.range_sigma_m);
    case fit::ParamError::kMinPoints:
      return std::to_string(p.min_cluster_points);
    case fit::ParamError::kMaxGap:
      return std::to_string(p.max_gap_beams);
    case fit::ParamError::kOk:
      break;
  }
  return {};
}

std::optional<SickConfig> parse(const YAML::Node& root, std::string& error) {
  SickConfig c;
  Reader r;
  r.known(root, "", {"sick", "fit", "server"});
  const YAML::Node sick = root["sick"];
  if (r.error.empty() && !sick) r.fail("sick", "section missing");
  r.known(sick, "sick",
          {"device", "baud", "probe_bauds", "angle_deg", "resolution_deg", "reply_timeout_s",
           "config_write_timeout_s", "max_retries", "baud_settle_s", "reopen_interval_s", "nodata_periods",
           "nodata_restart_s", "fault_retry_s", "frame_gap_s"});
  r.get(sick, "sick", "device", c.driver.device);
  sick::SessionConfig& s = c.driver.session;
  r.get(sick, "sick", "baud", s.target_baud);
  if (r.error.empty() && sick["probe_bauds"]) {
    const YAML::Node list = sick["probe_bauds"];
    if (!list.IsSequence() || list.size() != 3) {
      r.fail("sick.probe_bauds", "must list 3 rates (baud)");
    } else {
      for (std::size_t i = 0; i < 3 && r.error.empty(); ++i) {
        try {
          s.probe_bauds[i] = list[i].as<std::uint32_t>();
        } catch (const YAML::Exception&) {
          r.fail("sick.probe_bauds", "expected whole numbers (baud)");
        }
      }
    }
  }
  r.get(sick, "sick", "angle_deg", s.angle_deg);
  double resolution_deg = static_cast<double>(s.resolution_cdeg) / 100.0;
  r.get(sick, "sick", "resolution_deg", resolution_deg);
  r.get(sick, "sick", "reply_timeout_s", s.reply_timeout_s);
  r.get(sick, "sick", "config_write_timeout_s", s.config_write_timeout_s);
  int retries = s.max_retries;  // yaml-cpp would read a uint8_t as a character
  r.get(sick, "sick", "max_retries", retries);
  r.get(sick, "sick", "baud_settle_s", s.baud_settle_s);
  r.get(sick, "sick", "reopen_interval_s", s.reopen_interval_s);
  r.get(sick, "sick", "nodata_periods", s.nodata_periods);
  r.get(sick, "sick", "nodata_restart_s", s.nodata_restart_s);
  r.get(sick, "sick", "fault_retry_s", s.fault_retry_s);
  r.get(sick, "sick", "frame_gap_s", c.driver.frame_gap_s);

  const YAML::Node fit = root["fit"];
  r.known(fit, "fit",
          {"epsilon_m", "breakpoint_lambda_rad", "range_sigma_m", "max_gap_beams", "min_cluster_points",
           "refine_vertices"});
  r.get(fit, "fit", "epsilon_m", c.server.fit.epsilon_m);
  r.get(fit, "fit", "breakpoint_lambda_rad", c.server.fit.breakpoint_lambda_rad);
  r.get(fit, "fit", "range_sigma_m", c.server.fit.range_sigma_m);
  r.get(fit, "fit", "max_gap_beams", c.server.fit.max_gap_beams);
  r.get(fit, "fit", "min_cluster_points", c.server.fit.min_cluster_points);
  r.get(fit, "fit", "refine_vertices", c.server.fit.refine_vertices);

  const YAML::Node server = root["server"];
  r.known(server, "server", {"fit_polylines", "mode", "rate_tolerance_s"});
  r.get(server, "server", "fit_polylines", c.server.fit_polylines);
  r.get(server, "server", "rate_tolerance_s", c.server.rate_tolerance_s);
  std::string mode = "continuous";
  r.get(server, "server", "mode", mode);

  if (r.error.empty() && c.driver.device.empty()) r.fail("sick.device", "required (the serial device path)");
  if (r.error.empty()) {
    check_baud(r, "sick.baud", s.target_baud);
    for (const std::uint32_t b : s.probe_bauds) check_baud(r, "sick.probe_bauds", b);
  }
  if (r.error.empty()) {
    s.resolution_cdeg = static_cast<std::uint16_t>(std::lround(std::clamp(resolution_deg, 0.0, 100.0) * 100.0));
    if (s.angle_deg != 180 && s.angle_deg != 100) {
      r.fail("sick.angle_deg", "must be 180 or 100 deg, got " + std::to_string(s.angle_deg));
    } else if (sick::validate(s) == sick::SessionConfigError::kVariant) {
      r.fail("sick.resolution_deg", std::string("must be 0.5 or 1 deg at 180 deg (0.25, 0.5 or 1 at 100 deg), got ") +
                                        text_of(resolution_deg));
    }
  }
  if (r.error.empty() && (retries < 0 || retries > 10)) {
    r.fail("sick.max_retries", "must be 0..10, got " + std::to_string(retries));
  }
  s.max_retries = static_cast<std::uint8_t>(retries);
  if (r.error.empty()) {
    check_positive(r, "reply_timeout_s", s.reply_timeout_s);
    check_positive(r, "config_write_timeout_s", s.config_write_timeout_s);
    check_positive(r, "baud_settle_s", s.baud_settle_s, true);
    check_positive(r, "reopen_interval_s", s.reopen_interval_s);
    check_positive(r, "nodata_restart_s", s.nodata_restart_s, true);
    check_positive(r, "fault_retry_s", s.fault_retry_s);
    check_positive(r, "frame_gap_s", c.driver.frame_gap_s);
    if (!(s.nodata_periods >= 1.0)) r.fail("sick.nodata_periods", "must be >= 1 scan period, got " + text_of(s.nodata_periods));
  }
  if (r.error.empty()) {
    if (const auto e = fit::validate(c.server.fit); e != fit::ParamError::kOk) {
      r.error = std::string(fit::describe(e)) + ", got " + fit_value(e, c.server.fit);
    }
  }
  if (r.error.empty() && !(c.server.rate_tolerance_s >= 0.0 && c.server.rate_tolerance_s < 1.0)) {
    r.fail("server.rate_tolerance_s", "must be in [0, 1) s, got " + text_of(c.server.rate_tolerance_s));
  }
  if (r.error.empty()) {
    const auto start = parse_mode(mode);
    if (!start) {
      r.fail("server.mode", "must be continuous, rate:N, batch:N or mean:N, got '" + mode + "'");
    } else {
      c.start = *start;
    }
  }
  if (r.error.empty()) {
    if (const auto e = sick::validate(s); e != sick::SessionConfigError::kOk) r.error = sick::describe(e);
  }
  if (!r.error.empty()) {
    error = r.error;
    return std::nullopt;
  }
  return c;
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

std::optional<SickConfig> parse_sick_config(const std::string& yaml_text, std::string& error) {
  try {
    return parse(YAML::Load(yaml_text), error);
  } catch (const YAML::Exception& e) {
    error = e.what();
    return std::nullopt;
  }
}

std::optional<SickConfig> load_sick_config(const std::string& path, std::string& error) {
  std::ifstream in(path);
  if (!in) {
    error = path + ": cannot read the file";
    return std::nullopt;
  }
  std::stringstream text;
  text << in.rdbuf();
  auto c = parse_sick_config(text.str(), error);
  if (!c) error = path + ": " + error;
  return c;
}

}  // namespace nbvscout::sensor_server
