// Reader for CARMEN robot logs (plain or gzip), the format of the Radish
// SICK LMS data sets:
//   FLASER n r1 .. rn x y theta odom_x odom_y odom_theta timestamp host logger_timestamp
//   ODOM x y theta tv rv accel timestamp host logger_timestamp
// Ranges are metres, angles radians. In the "corrected" logs the FLASER pose
// is the SLAM-corrected pose (ground truth) and ODOM lines carry the robot's
// own odometry. Other message types (PARAM, NEFF, SYNC, ...) and comments
// are skipped. A malformed line is reported with its line number and the
// rest of the log is still read; a FLASER or ODOM line must have exactly the
// fields above (for FLASER: n + 9 after the count n), so a line whose
// declared count disagrees with its values is a bad line, not a scan with
// ranges taken for its pose. Rejected FLASER and ODOM lines are counted. A
// line over 1 MiB (a 1081-reading scan is about 10 kB) is a bad line whose
// rest is skipped, so no input grows the line buffer without bound.
//
// This is a tool-side reader (it allocates); scans reach the onboard fitter
// through to_scan(), which fills the fixed-capacity core::Scan.
#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/pose2.hpp"
#include "core/scan.hpp"

namespace nbvscout::carmen {

struct LaserRecord {
  std::size_t line = 0;  // 1-based line number in the file
  double timestamp = 0.0;
  std::vector<float> ranges;  // metres, as logged
  core::Pose2 pose;           // corrected pose (ground truth in *-corrected logs)
  core::Pose2 odom;           // odometry pose printed on the FLASER line
};

struct OdomRecord {
  std::size_t line = 0;
  double timestamp = 0.0;
  core::Pose2 pose;
  double tv = 0.0;  // m/s
  double rv = 0.0;  // rad/s
};

struct ParseError {
  std::size_t line = 0;
  std::string message;
};

struct Log {
  std::vector<LaserRecord> scans;
  std::vector<OdomRecord> odometry;
  std::vector<ParseError> errors;
  std::size_t lines = 0;
  std::size_t dropped_scans = 0;     // FLASER lines in `errors`
  std::size_t dropped_odometry = 0;  // ODOM lines in `errors`
};

// Appends what `text` (one line, without its newline) holds to `log`.
void parse_line(std::string_view text, std::size_t line_number, Log& log);

// Reads a whole log. Returns nullopt, with `error` set, only if the file
// cannot be opened or read; malformed lines land in Log::errors.
[[nodiscard]] std::optional<Log> read_log(const std::filesystem::path& path, std::string& error);

// What the bad lines cost: "1 scan dropped, 0 odometry lines dropped".
[[nodiscard]] std::string describe_dropped(const Log& log);
// Why a log without scans is of no use (an empty or 0-byte log is an error,
// not "0 scans fitted"): "<path>: no FLASER scans in 0 lines (0 bad)".
[[nodiscard]] std::string describe_no_scans(const Log& log, const std::filesystem::path& path);

// Bearing of beam i for logs with n beams over 180 deg. For n = 181 or 361
// beam i is at -90 deg + i * 180 deg / (n - 1). For n = 180 or 360 the CARMEN
// tools differ by half a step, so the convention is a choice:
//   kStartAtMinus90: beam i at -90 deg + i * 180 deg / n   (the default)
//   kCentred:        beam i at -90 deg + (i + 0.5) * 180 deg / n
enum class BearingConvention : std::uint8_t { kStartAtMinus90, kCentred };

struct ScanGeometry {
  float angle_min = 0.0F;        // radians
  float angle_increment = 0.0F;  // radians
};
[[nodiscard]] ScanGeometry geometry_for(std::size_t beams, BearingConvention convention) noexcept;

// Readings at or beyond this are "no return" (the logs use 50 m, 80 m and
// 81.83 m for it).
inline constexpr double kDefaultMaxValidRange = 50.0;

// Fills `out` from a record: NaN, inf, negative, zero and max-range readings
// become invalid beams. False if the record has more beams than core::Scan
// holds or fewer than 2.
[[nodiscard]] bool to_scan(const LaserRecord& record, BearingConvention convention,
                           double max_valid_range_m, core::Scan& out) noexcept;

}  // namespace nbvscout::carmen
