#include "offboard/carmen/carmen_log.hpp"

#include <zlib.h>

#include <array>
#include <charconv>
#include <cstring>
#include <cmath>
#include <numbers>

namespace nbvscout::carmen {

namespace {

class Tokens {
 public:
  explicit Tokens(std::string_view text) : text_(text) {}

  std::optional<std::string_view> next() {
    while (pos_ < text_.size() && (text_[pos_] == ' ' || text_[pos_] == '\t' || text_[pos_] == '\r')) ++pos_;
    if (pos_ >= text_.size()) return std::nullopt;
    const std::size_t start = pos_;
    while (pos_ < text_.size() && text_[pos_] != ' ' && text_[pos_] != '\t' && text_[pos_] != '\r') ++pos_;
    ++index_;
    return text_.substr(start, pos_ - start);
  }
  [[nodiscard]] std::size_t index() const { return index_; }

 private:
  std::string_view text_;
  std::size_t pos_ = 0;
  std::size_t index_ = 0;
};

// Parses a number; CARMEN writes "nan" and "inf" for some sensors, which
// from_chars accepts as well.
bool parse_double(std::string_view token, double& out) {
  const char* begin = token.data();
  const char* end = token.data() + token.size();
  if (begin != end && *begin == '+') ++begin;
  const auto [ptr, ec] = std::from_chars(begin, end, out);
  return ec == std::errc() && ptr == end;
}

class LineParser {
 public:
  LineParser(std::string_view text, std::size_t line, Log& log) : tokens_(text), line_(line), log_(log) {}

  bool number(const char* field, double& out) {
    const auto token = tokens_.next();
    if (!token) return fail(std::string("missing field '") + field + "'");
    if (!parse_double(*token, out)) {
      return fail(std::string("field '") + field + "' is not a number: '" + std::string(*token) + "'");
    }
    return true;
  }
  // Any token (the host name).
  bool field(const char* name) {
    if (!tokens_.next()) return fail(std::string("missing field '") + name + "'");
    return true;
  }
  // True if the line has nothing left.
  bool at_end() { return !tokens_.next(); }
  bool pose(const char* x, const char* y, const char* theta, core::Pose2& out) {
    return number(x, out.x) && number(y, out.y) && number(theta, out.theta);
  }
  bool fail(const std::string& message) {
    log_.errors.push_back(ParseError{line_, message});
    return false;
  }
  Tokens& tokens() { return tokens_; }

 private:
  Tokens tokens_;
  std::size_t line_;
  Log& log_;
};

constexpr std::size_t kMaxLoggedBeams = 1081;
// 1081 readings are about 10 kB of text; a longer line is not a log line.
constexpr std::size_t kMaxLineBytes = std::size_t{1} << 20;

// Number of white-space separated fields in `text`.
std::size_t count_fields(std::string_view text) {
  Tokens t(text);
  while (t.next()) {
  }
  return t.index();
}

// The FLASER fields after its ranges: x y theta odom_x odom_y odom_theta
// timestamp host logger_timestamp.
constexpr std::size_t kFlaserTrailingFields = 9;

bool parse_flaser(LineParser& p, std::string_view text, std::size_t line_number, Log& log) {
  LaserRecord rec;
  rec.line = line_number;
  double n = 0.0;
  if (!p.number("num_readings", n)) return false;
  if (n < 1.0 || n > static_cast<double>(kMaxLoggedBeams) || n != std::floor(n)) {
    return p.fail("num_readings " + std::to_string(n) + " is not a beam count in 1.." +
                  std::to_string(kMaxLoggedBeams));
  }
  const auto count = static_cast<std::size_t>(n);
  rec.ranges.resize(count);
  for (std::size_t i = 0; i < count; ++i) {
    double r = 0.0;
    const std::string field = "range[" + std::to_string(i) + "]";
    if (!p.number(field.c_str(), r)) return false;
    rec.ranges[i] = static_cast<float>(r);
  }
  double logger_timestamp = 0.0;
  if (!p.pose("x", "y", "theta", rec.pose) || !p.pose("odom_x", "odom_y", "odom_theta", rec.odom) ||
      !p.number("timestamp", rec.timestamp) || !p.field("host") || !p.number("logger_timestamp", logger_timestamp)) {
    return false;
  }
  if (!p.at_end()) {
    return p.fail("FLASER declares " + std::to_string(count) + " readings, so " + std::to_string(count) + " + " +
                  std::to_string(kFlaserTrailingFields) + " fields must follow the count, but the line has " +
                  std::to_string(count_fields(text) - 2));
  }
  log.scans.push_back(std::move(rec));
  return true;
}

bool parse_odom(LineParser& p, std::string_view text, std::size_t line_number, Log& log) {
  OdomRecord rec;
  rec.line = line_number;
  double accel = 0.0;
  double logger_timestamp = 0.0;
  if (!p.pose("x", "y", "theta", rec.pose) || !p.number("tv", rec.tv) || !p.number("rv", rec.rv) ||
      !p.number("accel", accel) || !p.number("timestamp", rec.timestamp) || !p.field("host") ||
      !p.number("logger_timestamp", logger_timestamp)) {
    return false;
  }
  if (!p.at_end()) {
    return p.fail("ODOM must have 9 fields (x y theta tv rv accel timestamp host logger_timestamp), the line has " +
                  std::to_string(count_fields(text) - 1));
  }
  log.odometry.push_back(rec);
  return true;
}

}  // namespace

void parse_line(std::string_view text, std::size_t line_number, Log& log) {
  LineParser p(text, line_number, log);
  const auto type = p.tokens().next();
  if (!type || type->front() == '#') return;
  if (*type == "FLASER") {
    if (!parse_flaser(p, text, line_number, log)) ++log.dropped_scans;
  } else if (*type == "ODOM") {
    if (!parse_odom(p, text, line_number, log)) ++log.dropped_odometry;
  }
}

std::optional<Log> read_log(const std::filesystem::path& path, std::string& error) {
  gzFile file = gzopen(path.c_str(), "rb");
  if (file == nullptr) {
    error = "cannot open " + path.string();
    return std::nullopt;
  }
  Log log;
  std::string line;
  std::array<char, 1 << 16> chunk{};
  std::size_t number = 0;
  bool overlong = false;  // the current line passed kMaxLineBytes: its rest is skipped
  while (true) {
    const char* got = gzgets(file, chunk.data(), static_cast<int>(chunk.size()));
    if (got == nullptr) break;
    if (!overlong) line.append(got);
    if (line.size() > kMaxLineBytes) {
      overlong = true;
      line.clear();
    }
    const bool ended = std::strchr(got, '\n') != nullptr;
    if (!ended && gzeof(file) == 0) continue;  // a line longer than the chunk: keep reading
    ++number;
    if (overlong) {
      log.errors.push_back(ParseError{number, "line longer than " + std::to_string(kMaxLineBytes) + " bytes"});
    } else {
      if (!line.empty() && line.back() == '\n') line.pop_back();
      parse_line(line, number, log);
    }
    line.clear();
    overlong = false;
  }
  int code = Z_OK;
  const char* message = gzerror(file, &code);
  const bool failed = code != Z_OK && code != Z_STREAM_END;
  if (failed) error = path.string() + ": " + message + " after line " + std::to_string(number);
  gzclose(file);
  log.lines = number;
  if (failed) log.errors.push_back(ParseError{number + 1, "read error: " + error});
  return log;
}

std::string describe_dropped(const Log& log) {
  return std::to_string(log.dropped_scans) + (log.dropped_scans == 1 ? " scan" : " scans") + " dropped, " +
         std::to_string(log.dropped_odometry) + (log.dropped_odometry == 1 ? " odometry line" : " odometry lines") +
         " dropped";
}

std::string describe_no_scans(const Log& log, const std::filesystem::path& path) {
  return path.string() + ": no FLASER scans in " + std::to_string(log.lines) + " lines (" +
         std::to_string(log.errors.size()) + " bad)";
}

ScanGeometry geometry_for(std::size_t beams, BearingConvention convention) noexcept {
  constexpr double kHalfPi = std::numbers::pi / 2.0;
  if (beams < 2) return ScanGeometry{static_cast<float>(-kHalfPi), 0.0F};
  if (beams % 2 == 1) {
    return ScanGeometry{static_cast<float>(-kHalfPi), static_cast<float>(std::numbers::pi / static_cast<double>(beams - 1))};
  }
  const double step = std::numbers::pi / static_cast<double>(beams);
  const double first = convention == BearingConvention::kCentred ? -kHalfPi + 0.5 * step : -kHalfPi;
  return ScanGeometry{static_cast<float>(first), static_cast<float>(step)};
}

bool to_scan(const LaserRecord& record, BearingConvention convention, double max_valid_range_m,
             core::Scan& out) noexcept {
  const std::size_t n = record.ranges.size();
  if (n < 2 || n > core::Scan::capacity()) return false;
  const ScanGeometry g = geometry_for(n, convention);
  out.stamp_s = record.timestamp;
  out.angle_min = g.angle_min;
  out.angle_increment = g.angle_increment;
  out.count = static_cast<std::uint16_t>(n);
  for (std::size_t i = 0; i < n; ++i) out.range[i] = core::sanitize_range(record.ranges[i], 0.0, max_valid_range_m);
  return true;
}

}  // namespace nbvscout::carmen
