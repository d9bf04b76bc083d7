// Pairing of a CARMEN log's scans with its raw ODOM lines, the odometry
// prior of the layout command (never the corrected FLASER poses).
//   timestamp: the ODOM line carrying the scan's own timestamp (intel,
//              aces, freiburg-079, where file order is not time order);
//   file order: the last ODOM line before the scan's line (csail, whose
//              six-digit timestamps are all equal);
//   auto: timestamp when the scans' timestamps are distinct and every scan
//         finds its ODOM line, file order otherwise.
// A scan with no odometry found gets none (the caller holds the last one);
// ODOM lines whose pose is not finite (the logs may print nan) are ignored.
//
// Memory: O(scans + odometry). Complexity: O((s + o) log o).
#pragma once

#include <cstddef>
#include <optional>
#include <string_view>
#include <vector>

#include "offboard/carmen/carmen_log.hpp"

namespace nbvscout::cli {

enum class OdometryPairing : unsigned char { kAuto, kTimestamp, kFileOrder };

struct PairedOdometry {
  std::vector<std::optional<core::Pose2>> per_scan;
  OdometryPairing used = OdometryPairing::kTimestamp;
  std::size_t missing = 0;
};

[[nodiscard]] PairedOdometry pair_odometry(const carmen::Log& log, OdometryPairing pairing);
[[nodiscard]] std::string_view describe(OdometryPairing p) noexcept;

}  // namespace nbvscout::cli
