// The layout command's pairing of scans with raw odometry, and its handling
// of bad arguments.
#include <gtest/gtest.h>

#include <sstream>

#include "offboard/cli/carmen_odometry.hpp"
#include "offboard/cli/layout_command.hpp"

namespace nbvscout::cli {
namespace {

carmen::Log log_of(const std::vector<std::string>& lines) {
  carmen::Log log;
  for (std::size_t i = 0; i < lines.size(); ++i) carmen::parse_line(lines[i], i + 1, log);
  EXPECT_TRUE(log.errors.empty());
  return log;
}

TEST(OdometryPairing, ByTimestampWhereFileOrderIsNotTimeOrder) {
  const carmen::Log log = log_of({
      "ODOM 1 0 0 0 0 0 10.0 h 10.0",
      "FLASER 3 1 1 1 9 9 9 9 9 9 11.0 h 11.0",  // its ODOM comes after it
      "ODOM 2 0 0 0 0 0 11.0 h 11.0",
      "FLASER 3 1 1 1 9 9 9 9 9 9 10.0 h 10.0",
  });
  const PairedOdometry p = pair_odometry(log, OdometryPairing::kAuto);
  EXPECT_EQ(p.used, OdometryPairing::kTimestamp);
  ASSERT_EQ(p.per_scan.size(), 2U);
  EXPECT_DOUBLE_EQ(p.per_scan[0]->x, 2.0);
  EXPECT_DOUBLE_EQ(p.per_scan[1]->x, 1.0);
  EXPECT_EQ(p.missing, 0U);
}

TEST(OdometryPairing, ByFileOrderWhenTimestampsRepeat) {
  // csail-like: every stamp printed as the same six digits.
  const carmen::Log log = log_of({
      "FLASER 3 1 1 1 9 9 9 9 9 9 1.13486e+09 h 1.13486e+09",  // no ODOM before it
      "ODOM 1 0 0 0 0 0 1.13486e+09 h 1.13486e+09",
      "ODOM 2 0 0 0 0 0 1.13486e+09 h 1.13486e+09",
      "FLASER 3 1 1 1 9 9 9 9 9 9 1.13486e+09 h 1.13486e+09",
      "ODOM 3 0 0 0 0 0 1.13486e+09 h 1.13486e+09",
      "FLASER 3 1 1 1 9 9 9 9 9 9 1.13486e+09 h 1.13486e+09",
  });
  const PairedOdometry p = pair_odometry(log, OdometryPairing::kAuto);
  EXPECT_EQ(p.used, OdometryPairing::kFileOrder);
  ASSERT_EQ(p.per_scan.size(), 3U);
  EXPECT_FALSE(p.per_scan[0].has_value());
  EXPECT_DOUBLE_EQ(p.per_scan[1]->x, 2.0);  // the last ODOM line before the scan
  EXPECT_DOUBLE_EQ(p.per_scan[2]->x, 3.0);
  EXPECT_EQ(p.missing, 1U);
  // Forced timestamp pairing on such a log pairs every scan with one ODOM line.
  EXPECT_EQ(pair_odometry(log, OdometryPairing::kTimestamp).used, OdometryPairing::kTimestamp);
}

TEST(OdometryPairing, NotFinitePosesAreIgnored) {
  const carmen::Log log = log_of({
      "ODOM 1 0 0 0 0 0 10.0 h 10.0",
      "ODOM nan 0 0 0 0 0 11.0 h 11.0",
      "FLASER 3 1 1 1 9 9 9 9 9 9 10.0 h 10.0",
      "FLASER 3 1 1 1 9 9 9 9 9 9 11.0 h 11.0",
  });
  const PairedOdometry p = pair_odometry(log, OdometryPairing::kTimestamp);
  ASSERT_EQ(p.per_scan.size(), 2U);
  EXPECT_DOUBLE_EQ(p.per_scan[0]->x, 1.0);
  EXPECT_FALSE(p.per_scan[1].has_value());
  EXPECT_EQ(p.missing, 1U);
}

TEST(LayoutCommand, ABadConfigurationIsReportedAndNothingRuns) {
  LayoutOptions o;
  o.carmen = "/nonexistent.log.gz";
  o.config = std::string(NBVSCOUT_SOURCE_DIR) + "/tests/offboard/cli/CMakeLists.txt";  // not YAML of ours
  std::ostringstream log;
  EXPECT_EQ(run_layout(o, log), 2);
  EXPECT_NE(log.str().find("nbvscout layout:"), std::string::npos);
}

TEST(LayoutCommand, AMissingLogIsReported) {
  LayoutOptions o;
  o.carmen = "/nonexistent.log.gz";
  std::ostringstream log;
  EXPECT_EQ(run_layout(o, log), 1);
  EXPECT_NE(log.str().find("cannot open"), std::string::npos);
}

}  // namespace
}  // namespace nbvscout::cli
