#include "onboard/sensor_server/sick_config.hpp"

#include <yaml-cpp/yaml.h>

#include <array>
#include <charconv>
#include <cmath>
#include <fstream>
#include <sstream>

#include "yaml_config/field_table.hpp"

namespace nbvscout::sensor_server {

namespace {

using yaml_config::field;
using yaml_config::text_of;

// The file's form of SickConfig: resolution in degrees and the start mode
// as text, converted after the read.
struct SickFile {
  SickConfig c;
  double resolution_deg = SickConfig{}.driver.session.resolution_cdeg / 100.0;
  std::string mode = "continuous";
};

using F = SickFile;
using Dr = sick::DriverConfig;
using S = sick::SessionConfig;
using Sv = ServerConfig;
using P = fit::FitParams;

constexpr yaml_config::Range kAny{};
constexpr yaml_config::Range kPositive{0.0, yaml_config::kNoLimit, true};
constexpr yaml_config::Range kNonNegative{0.0, yaml_config::kNoLimit};

// sick.yaml; every key optional (the structs' initialisers are the defaults);
// sick.probe_bauds (a list) and the checks across keys are code after the read.
constexpr std::array<yaml_config::Field<F>, 22> kFields{
    field<&F::c, &SickConfig::driver, &Dr::device>("sick.device", "", kAny, "serial device path"),
    field<&F::c, &SickConfig::driver, &Dr::session, &S::target_baud>("sick.baud", "baud", kAny,
                                                                      "streaming rate: 9600, 38400 or 500000"),
    field<&F::c, &SickConfig::driver, &Dr::session, &S::angle_deg>("sick.angle_deg", "deg", kAny,
                                                                    "field of view: 180 or 100"),
    field<&F::resolution_deg>("sick.resolution_deg", "deg", {0.0, 100.0}, "beam spacing: 0.5 or 1 (0.25 at 100 deg)"),
    field<&F::c, &SickConfig::driver, &Dr::session, &S::reply_timeout_s>("sick.reply_timeout_s", "s", kPositive,
                                                                          "wait for a reply, plus its wire time"),
    field<&F::c, &SickConfig::driver, &Dr::session, &S::config_write_timeout_s>(
        "sick.config_write_timeout_s", "s", kPositive, "wait for 0x77 (EEPROM write)"),
    field<&F::c, &SickConfig::driver, &Dr::session, &S::max_retries>("sick.max_retries", "", {0, 10},
                                                                      "resends after a NAK or a time-out"),
    field<&F::c, &SickConfig::driver, &Dr::session, &S::baud_settle_s>("sick.baud_settle_s", "s", kNonNegative,
                                                                        "wait after 0xA0 before switching the port"),
    field<&F::c, &SickConfig::driver, &Dr::session, &S::reopen_interval_s>("sick.reopen_interval_s", "s", kPositive,
                                                                            "retry period to reopen the device"),
    field<&F::c, &SickConfig::driver, &Dr::session, &S::nodata_periods>("sick.nodata_periods", "scan periods",
                                                                         {1.0, yaml_config::kNoLimit},
                                                                         "without a valid telegram: NoData"),
    field<&F::c, &SickConfig::driver, &Dr::session, &S::nodata_restart_s>(
        "sick.nodata_restart_s", "s", kNonNegative, "further silence in NoData: restart the sequence"),
    field<&F::c, &SickConfig::driver, &Dr::session, &S::fault_retry_s>("sick.fault_retry_s", "s", kPositive,
                                                                        "wait in Fault before retrying"),
    field<&F::c, &SickConfig::driver, &Dr::frame_gap_s>("sick.frame_gap_s", "s", kPositive,
                                                         "silence that abandons a partial telegram"),
    field<&F::c, &SickConfig::server, &Sv::fit, &P::epsilon_m>("fit.epsilon_m", "m", kAny, "polyline error bound"),
    field<&F::c, &SickConfig::server, &Sv::fit, &P::breakpoint_lambda_rad>("fit.breakpoint_lambda_rad", "rad", kAny,
                                                                           "breakpoint detector's grazing angle"),
    field<&F::c, &SickConfig::server, &Sv::fit, &P::range_sigma_m>("fit.range_sigma_m", "m", kAny,
                                                                   "range noise of the LMS"),
    field<&F::c, &SickConfig::server, &Sv::fit, &P::max_gap_beams>("fit.max_gap_beams", "", kAny,
                                                                   "invalid beams bridged inside a cluster"),
    field<&F::c, &SickConfig::server, &Sv::fit, &P::min_cluster_points>("fit.min_cluster_points", "", kAny,
                                                                        "smaller clusters are dropped"),
    field<&F::c, &SickConfig::server, &Sv::fit, &P::refine_vertices>("fit.refine_vertices", "", kAny,
                                                                      "refine the polyline vertices"),
    field<&F::c, &SickConfig::server, &Sv::fit_polylines>("server.fit_polylines", "", kAny, "fit each scan handed out"),
    field<&F::mode>("server.mode", "", kAny, "continuous, rate:N, batch:N or mean:N"),
    field<&F::c, &SickConfig::server, &Sv::rate_tolerance_s>("server.rate_tolerance_s", "s", {0.0, 1.0, false, true},
                                                             "read-stamp jitter a speed mode absorbs"),
};

std::string check_baud(const std::string& key, std::uint32_t baud) {
  if (sick::baud_mode_byte(baud) != 0) return {};
  return key + ": must be 9600, 38400 or 500000 baud, got " + std::to_string(baud);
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

std::string parse(const YAML::Node& root, SickConfig& out) {
  SickFile f;
  if (std::string e = yaml_config::read_table<F>(root, kFields, f, "", yaml_config::Presence::kOptional,
                                                 {"sick.probe_bauds"});
      !e.empty()) {
    return e;
  }
  if (!root["sick"]) return "sick: section missing";
  SickConfig& c = f.c;
  sick::SessionConfig& s = c.driver.session;
  if (const YAML::Node list = root["sick"]["probe_bauds"]) {
    if (!list.IsSequence() || list.size() != 3) return "sick.probe_bauds: must list 3 rates (baud)";
    for (std::size_t i = 0; i < 3; ++i) {
      try {
        s.probe_bauds[i] = list[i].as<std::uint32_t>();
      } catch (const YAML::Exception&) {
        return "sick.probe_bauds: expected whole numbers (baud)";
      }
    }
  }
  if (c.driver.device.empty()) return "sick.device: required (the serial device path)";
  if (std::string e = check_baud("sick.baud", s.target_baud); !e.empty()) return e;
  for (const std::uint32_t b : s.probe_bauds) {
    if (std::string e = check_baud("sick.probe_bauds", b); !e.empty()) return e;
  }
  s.resolution_cdeg = static_cast<std::uint16_t>(std::lround(f.resolution_deg * 100.0));
  if (s.angle_deg != 180 && s.angle_deg != 100) {
    return "sick.angle_deg: must be 180 or 100 deg, got " + std::to_string(s.angle_deg);
  }
  if (sick::validate(s) == sick::SessionConfigError::kVariant) {
    return "sick.resolution_deg: must be 0.5 or 1 deg at 180 deg (0.25, 0.5 or 1 at 100 deg), got " +
           text_of(f.resolution_deg);
  }
  if (const auto e = fit::validate(c.server.fit); e != fit::ParamError::kOk) {
    return std::string(fit::describe(e)) + ", got " + fit_value(e, c.server.fit);
  }
  const auto start = parse_mode(f.mode);
  if (!start) return "server.mode: must be continuous, rate:N, batch:N or mean:N, got '" + f.mode + "'";
  c.start = *start;
  if (const auto e = sick::validate(s); e != sick::SessionConfigError::kOk) return sick::describe(e);
  out = c;
  return {};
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
  SickConfig c;
  try {
    error = parse(YAML::Load(yaml_text), c);
  } catch (const YAML::Exception& e) {
    error = e.what();
  }
  if (!error.empty()) return std::nullopt;
  return c;
}

std::string mode_text(const StartMode& m) {
  switch (m.mode) {
    case Mode::kContinuous:
      return "continuous";
    case Mode::kRate:
      return "rate:" + std::to_string(m.value);
    case Mode::kBatch:
      return "batch:" + std::to_string(m.value);
    case Mode::kMean:
      return "mean:" + std::to_string(m.value);
  }
  return "?";
}

void print_sick_config(std::ostream& out, const SickConfig& c, const std::string& prefix,
                       const yaml_config::Origins& origins) {
  SickFile f{c, c.driver.session.resolution_cdeg / 100.0, mode_text(c.start)};
  const auto origin = [&](const char* key) {
    const auto o = origins.find(key);
    return o == origins.end() ? std::string("default") : o->second;
  };
  const std::uint32_t* b = c.driver.session.probe_bauds;
  yaml_config::print_table<F>(out, std::span(kFields).first(3), f, prefix, origins);
  yaml_config::print_line(out, yaml_config::key_path(prefix, "sick.probe_bauds"),
                          "[" + std::to_string(b[0]) + ", " + std::to_string(b[1]) + ", " + std::to_string(b[2]) + "]",
                          "baud", origin("sick.probe_bauds"), "rates tried at start-up, in order");
  yaml_config::print_table<F>(out, std::span(kFields).subspan(3), f, prefix, origins);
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
