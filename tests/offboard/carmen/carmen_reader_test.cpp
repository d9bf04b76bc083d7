#include <gtest/gtest.h>
#include <zlib.h>

#include <cmath>
#include <filesystem>
#include <numbers>
#include <sstream>
#include <string>

#include "offboard/carmen/carmen_log.hpp"

namespace nbvscout::carmen {
namespace {

std::filesystem::path write_gz(const std::string& name, const std::string& text) {
  const auto path = std::filesystem::temp_directory_path() / name;
  gzFile f = gzopen(path.c_str(), "wb");
  EXPECT_NE(f, nullptr);
  EXPECT_EQ(gzwrite(f, text.data(), static_cast<unsigned>(text.size())), static_cast<int>(text.size()));
  gzclose(f);
  return path;
}

TEST(CarmenParse, ReadsFlaserAndOdom) {
  Log log;
  parse_line("FLASER 3 1.5 nan 81.83 0.1 0.2 0.3 1.1 1.2 1.3 100.5 host 100.6", 7, log);
  parse_line("ODOM 1.0 2.0 0.5 0.3 0.1 0 101.25 host 101.3", 8, log);
  ASSERT_EQ(log.scans.size(), 1U);
  ASSERT_EQ(log.odometry.size(), 1U);
  EXPECT_TRUE(log.errors.empty());
  const LaserRecord& s = log.scans[0];
  EXPECT_EQ(s.line, 7U);
  ASSERT_EQ(s.ranges.size(), 3U);
  EXPECT_NEAR(s.ranges[0], 1.5F, 1e-6F);
  EXPECT_TRUE(std::isnan(s.ranges[1]));
  EXPECT_NEAR(s.pose.theta, 0.3, 1e-12);
  EXPECT_NEAR(s.odom.x, 1.1, 1e-12);
  EXPECT_NEAR(s.timestamp, 100.5, 1e-12);
  EXPECT_NEAR(log.odometry[0].pose.y, 2.0, 1e-12);
  EXPECT_NEAR(log.odometry[0].timestamp, 101.25, 1e-12);
}

TEST(CarmenParse, SkipsOtherMessagesAndComments) {
  Log log;
  parse_line("# FLASER num_readings [range_readings] x y theta", 1, log);
  parse_line("PARAM robot_use_laser on 1 b21 1", 2, log);
  parse_line("NEFF 15", 3, log);
  parse_line("", 4, log);
  EXPECT_TRUE(log.scans.empty());
  EXPECT_TRUE(log.errors.empty());
}

TEST(CarmenParse, BadLinesNameTheirLineAndField) {
  Log log;
  parse_line("FLASER 3 1.0 2.0", 12, log);
  parse_line("FLASER 2 1.0 x2 0 0 0 0 0 0 1 h 1", 13, log);
  parse_line("FLASER -4 1.0", 14, log);
  parse_line("ODOM 1 2", 15, log);
  ASSERT_EQ(log.errors.size(), 4U);
  EXPECT_EQ(log.errors[0].line, 12U);
  EXPECT_NE(log.errors[0].message.find("range[2]"), std::string::npos) << log.errors[0].message;
  EXPECT_EQ(log.errors[1].line, 13U);
  EXPECT_NE(log.errors[1].message.find("'x2'"), std::string::npos) << log.errors[1].message;
  EXPECT_EQ(log.errors[2].line, 14U);
  EXPECT_EQ(log.errors[3].line, 15U);
  EXPECT_NE(log.errors[3].message.find("theta"), std::string::npos) << log.errors[3].message;
  EXPECT_TRUE(log.scans.empty());
}

// Issue 13: a line is checked against its declared count, so a FLASER that
// declares 5 readings but carries 180 is not read as 5 beams with the rest
// taken as its pose and time.
std::string flaser(int declared, int values, const std::string& tail = " 0 0 0 0 0 0 5.0 host 5.0") {
  std::ostringstream line;
  line << "FLASER " << declared;
  for (int i = 0; i < values; ++i) line << ' ' << 1.0 + 0.01 * i;
  line << tail;
  return line.str();
}

TEST(CarmenParse, AFieldCountThatDisagreesWithTheDeclaredCountIsABadLine) {
  Log log;
  parse_line(flaser(5, 180), 21, log);
  ASSERT_EQ(log.errors.size(), 1U);
  EXPECT_EQ(log.errors[0].line, 21U);
  EXPECT_NE(log.errors[0].message.find("declares 5 readings"), std::string::npos) << log.errors[0].message;
  EXPECT_NE(log.errors[0].message.find("189"), std::string::npos) << log.errors[0].message;
  EXPECT_TRUE(log.scans.empty());
  EXPECT_EQ(log.dropped_scans, 1U);
  parse_line(flaser(180, 180), 22, log);
  EXPECT_EQ(log.scans.size(), 1U) << "the same values with the right count are a scan";
  EXPECT_EQ(log.errors.size(), 1U);
}

TEST(CarmenParse, TheTrailingFieldsAreRequiredToo) {
  Log log;
  parse_line(flaser(3, 3, " 0 0 0 0 0 0 5.0"), 1, log);          // no host, no logger_timestamp
  parse_line(flaser(3, 3, " 0 0 0 0 0 0 5.0 host"), 2, log);     // no logger_timestamp
  parse_line(flaser(3, 3, " 0 0 0 0 0 0 5.0 host 5.0 7"), 3, log);  // one field too many
  parse_line("ODOM 1 2 0.5 0.3 0.1 0 101.25", 4, log);
  parse_line("ODOM 1 2 0.5 0.3 0.1 0 101.25 host 101.3 9", 5, log);
  ASSERT_EQ(log.errors.size(), 5U);
  EXPECT_NE(log.errors[0].message.find("'host'"), std::string::npos) << log.errors[0].message;
  EXPECT_NE(log.errors[1].message.find("'logger_timestamp'"), std::string::npos) << log.errors[1].message;
  EXPECT_NE(log.errors[2].message.find("declares 3 readings"), std::string::npos) << log.errors[2].message;
  EXPECT_NE(log.errors[3].message.find("'host'"), std::string::npos) << log.errors[3].message;
  EXPECT_NE(log.errors[4].message.find("9 fields"), std::string::npos) << log.errors[4].message;
  EXPECT_TRUE(log.scans.empty());
  EXPECT_TRUE(log.odometry.empty());
  EXPECT_EQ(log.dropped_scans, 3U);
  EXPECT_EQ(log.dropped_odometry, 2U);
}

TEST(CarmenRead, GzipLogWithABadLineKeepsTheOtherScans) {
  const auto path = write_gz("nbvscout_reader_test.log.gz",
                             "FLASER 2 1 2 0 0 0 0 0 0 1.0 h 1\n"
                             "FLASER 2 1 oops 0 0 0 0 0 0 2.0 h 2\n"
                             "FLASER 2 3 4 0 0 0 0 0 0 3.0 h 3\n");
  std::string error;
  const auto log = read_log(path, error);
  ASSERT_TRUE(log) << error;
  EXPECT_EQ(log->lines, 3U);
  ASSERT_EQ(log->scans.size(), 2U);
  EXPECT_NEAR(log->scans[1].timestamp, 3.0, 1e-12);
  ASSERT_EQ(log->errors.size(), 1U);
  EXPECT_EQ(log->errors[0].line, 2U);
  std::filesystem::remove(path);
}

TEST(CarmenRead, AnOverlongLineIsABadLineNotAnAllocation) {
  // A log's longest line is about 10 kB (1081 readings); one that never
  // ends would grow the line buffer without bound.
  const auto path = write_gz("nbvscout_reader_long.log.gz", std::string(3 << 20, '7') + "\n" +
                                                               "FLASER 2 1 2 0 0 0 0 0 0 1.0 h 1\n");
  std::string error;
  const auto log = read_log(path, error);
  ASSERT_TRUE(log) << error;
  ASSERT_EQ(log->errors.size(), 1U);
  EXPECT_EQ(log->errors[0].line, 1U);
  EXPECT_NE(log->errors[0].message.find("longer than"), std::string::npos) << log->errors[0].message;
  ASSERT_EQ(log->scans.size(), 1U);
  EXPECT_EQ(log->scans[0].line, 2U);
  std::filesystem::remove(path);
}

TEST(CarmenRead, MissingFileIsAClearError) {
  std::string error;
  EXPECT_FALSE(read_log("/nonexistent/nbvscout.log.gz", error));
  EXPECT_NE(error.find("/nonexistent/nbvscout.log.gz"), std::string::npos);
}

TEST(CarmenGeometry, OddCountsSpanExactly180Degrees) {
  for (std::size_t n : {181U, 361U}) {
    const ScanGeometry g = geometry_for(n, BearingConvention::kStartAtMinus90);
    EXPECT_NEAR(g.angle_min, -std::numbers::pi / 2, 1e-6);
    EXPECT_NEAR(g.angle_min + g.angle_increment * static_cast<double>(n - 1), std::numbers::pi / 2, 1e-5);
    const ScanGeometry c = geometry_for(n, BearingConvention::kCentred);
    EXPECT_EQ(c.angle_min, g.angle_min) << "the convention only matters for even counts";
  }
}

TEST(CarmenGeometry, EvenCountsFollowTheChosenConvention) {
  const ScanGeometry start = geometry_for(180, BearingConvention::kStartAtMinus90);
  EXPECT_NEAR(start.angle_min, -std::numbers::pi / 2, 1e-6);
  EXPECT_NEAR(start.angle_increment, std::numbers::pi / 180, 1e-7);
  EXPECT_NEAR(start.angle_min + 179 * start.angle_increment, 89.0 * std::numbers::pi / 180, 1e-5);
  const ScanGeometry centred = geometry_for(360, BearingConvention::kCentred);
  EXPECT_NEAR(centred.angle_min, -89.75 * std::numbers::pi / 180, 1e-6);
  EXPECT_NEAR(centred.angle_min + 359 * centred.angle_increment, 89.75 * std::numbers::pi / 180, 1e-5);
}

TEST(CarmenToScan, InvalidReadingsBecomeInvalidBeams) {
  LaserRecord rec;
  rec.ranges = {1.0F, NAN, INFINITY, -1.0F, 0.0F, 81.83F, 50.0F, 49.9F};
  core::Scan scan;
  ASSERT_TRUE(to_scan(rec, BearingConvention::kStartAtMinus90, kDefaultMaxValidRange, scan));
  EXPECT_EQ(scan.count, 8);
  const bool expected[] = {true, false, false, false, false, false, false, true};
  for (std::size_t i = 0; i < 8; ++i) EXPECT_EQ(scan.valid(i), expected[i]) << "beam " << i;
  rec.ranges.assign(402, 1.0F);
  EXPECT_FALSE(to_scan(rec, BearingConvention::kStartAtMinus90, kDefaultMaxValidRange, scan));
}

}  // namespace
}  // namespace nbvscout::carmen
