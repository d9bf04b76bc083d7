#include "offboard/cli/carmen_odometry.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>

namespace nbvscout::cli {

namespace {

bool finite(const core::Pose2& p) { return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.theta); }

PairedOdometry by_timestamp(const carmen::Log& log) {
  std::map<double, core::Pose2> at;
  for (const carmen::OdomRecord& o : log.odometry) {
    if (finite(o.pose)) at.emplace(o.timestamp, o.pose);
  }
  PairedOdometry p;
  p.used = OdometryPairing::kTimestamp;
  for (const carmen::LaserRecord& s : log.scans) {
    const auto it = at.find(s.timestamp);
    if (it == at.end()) {
      p.per_scan.emplace_back(std::nullopt);
      ++p.missing;
    } else {
      p.per_scan.emplace_back(it->second);
    }
  }
  return p;
}

PairedOdometry by_file_order(const carmen::Log& log) {
  std::vector<const carmen::OdomRecord*> odo;
  for (const carmen::OdomRecord& o : log.odometry) {
    if (finite(o.pose)) odo.push_back(&o);
  }
  std::sort(odo.begin(), odo.end(), [](const auto* a, const auto* b) { return a->line < b->line; });
  PairedOdometry p;
  p.used = OdometryPairing::kFileOrder;
  for (const carmen::LaserRecord& s : log.scans) {
    const auto it = std::lower_bound(odo.begin(), odo.end(), s.line,
                                     [](const carmen::OdomRecord* o, std::size_t line) { return o->line < line; });
    if (it == odo.begin()) {
      p.per_scan.emplace_back(std::nullopt);
      ++p.missing;
    } else {
      p.per_scan.emplace_back((*(it - 1))->pose);
    }
  }
  return p;
}

}  // namespace

PairedOdometry pair_odometry(const carmen::Log& log, OdometryPairing pairing) {
  if (pairing == OdometryPairing::kTimestamp) return by_timestamp(log);
  if (pairing == OdometryPairing::kFileOrder) return by_file_order(log);
  std::set<double> stamps;
  for (const carmen::LaserRecord& s : log.scans) stamps.insert(s.timestamp);
  if (stamps.size() == log.scans.size()) {
    PairedOdometry p = by_timestamp(log);
    if (p.missing == 0) return p;
  }
  return by_file_order(log);
}

std::string_view describe(OdometryPairing p) noexcept {
  switch (p) {
    case OdometryPairing::kAuto:
      return "auto";
    case OdometryPairing::kTimestamp:
      return "timestamp";
    case OdometryPairing::kFileOrder:
      return "file order";
  }
  return "?";
}

}  // namespace nbvscout::cli
