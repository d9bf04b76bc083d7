// The emulator's scan sources: ray casting a room, replaying a CARMEN log.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <numbers>
#include <vector>

#include "sim/lms_emulator/carmen_scan_source.hpp"
#include "sim/lms_emulator/raycast_scan_source.hpp"
#include "sim/lms_emulator/rectangle_room.hpp"

namespace nbvscout::lms_emulator {
namespace {

const BeamGeometry kHalfDegree{-std::numbers::pi / 2, std::numbers::pi / 360, 361};

TEST(RaycastScanSource, SeesTheWallsOfARectangularRoom) {
  const RectangleRoom room(6.0, 4.0);
  RaycastScanSource source(room, core::Pose2{2.0, 1.0, 0.0}, 50.0);
  std::vector<float> r(361);
  ASSERT_TRUE(source.scan_at(0.0, kHalfDegree, r));
  EXPECT_NEAR(r[0], 1.0, 1e-5);    // -90 deg: the wall y = 0
  EXPECT_NEAR(r[180], 4.0, 1e-5);  // straight ahead: x = 6
  EXPECT_NEAR(r[360], 3.0, 1e-5);  // +90 deg: y = 4
  EXPECT_NEAR(r[270], std::min(4.0 / std::cos(std::numbers::pi / 4), 3.0 / std::sin(std::numbers::pi / 4)), 1e-4);
  source.set_pose(core::Pose2{2.0, 1.0, std::numbers::pi / 2});
  ASSERT_TRUE(source.scan_at(0.0, kHalfDegree, r));
  EXPECT_NEAR(r[180], 3.0, 1e-5);  // now facing +y
  RaycastScanSource short_range(room, core::Pose2{2.0, 1.0, 0.0}, 2.0);
  ASSERT_TRUE(short_range.scan_at(0.0, kHalfDegree, r));
  EXPECT_TRUE(std::isinf(r[180]) && r[180] > 0.0F);  // no object within range
  EXPECT_NEAR(r[0], 1.0, 1e-5);
}

TEST(CarmenScanSource, ReplaysARealLogAtTheSensorRate) {
  const std::string path = std::string(NBVSCOUT_DATA_DIR) + "/carmen/csail-corrected.log.gz";
  if (!std::filesystem::exists(path)) GTEST_SKIP() << path << " not found (set NBVSCOUT_DATA_DIR)";
  CarmenScanSource source(path, ReplayClock::kSensorRate, carmen::BearingConvention::kStartAtMinus90, 50.0);
  ASSERT_TRUE(source.ok()) << source.error();
  EXPECT_EQ(source.size(), 406U);
  std::vector<float> a(361);
  std::vector<float> b(361);
  ASSERT_TRUE(source.scan_at(0.0, kHalfDegree, a));
  ASSERT_TRUE(source.scan_at(0.0, kHalfDegree, b));
  EXPECT_EQ(source.last_index(), 1U);  // one log scan per sensor period
  int valid = 0;
  int differ = 0;
  for (std::size_t i = 0; i < 361; ++i) {
    valid += std::isfinite(a[i]) ? 1 : 0;
    differ += (std::isfinite(a[i]) && std::isfinite(b[i]) && a[i] != b[i]) ? 1 : 0;
  }
  EXPECT_GT(valid, 200);
  EXPECT_GT(differ, 0);
  // 361-beam log onto the 361-beam sensor: beams map one to one.
  CarmenScanSource again(path, ReplayClock::kSensorRate, carmen::BearingConvention::kStartAtMinus90, 50.0);
  std::vector<float> c(361);
  ASSERT_TRUE(again.scan_at(0.0, kHalfDegree, c));
  for (std::size_t i = 0; i < 361; ++i) {
    if (std::isfinite(a[i])) {
      EXPECT_EQ(a[i], c[i]);
    }
  }
}

TEST(CarmenScanSource, ResamplesA180BeamLogOntoTheSensorsBeams) {
  const std::string path = std::string(NBVSCOUT_DATA_DIR) + "/carmen/intel-corrected.log.gz";
  if (!std::filesystem::exists(path)) GTEST_SKIP() << path << " not found (set NBVSCOUT_DATA_DIR)";
  CarmenScanSource source(path, ReplayClock::kRecorded, carmen::BearingConvention::kStartAtMinus90, 50.0);
  ASSERT_TRUE(source.ok()) << source.error();
  const BeamGeometry one_degree{-std::numbers::pi / 2, std::numbers::pi / 180, 181};
  std::vector<float> r(181);
  ASSERT_TRUE(source.scan_at(0.0, one_degree, r));
  EXPECT_EQ(source.last_index(), 0U);
  ASSERT_TRUE(source.scan_at(0.001, one_degree, r));
  EXPECT_EQ(source.last_index(), 0U);  // as recorded: still the first scan 1 ms later
  ASSERT_TRUE(source.scan_at(60.0, one_degree, r));
  EXPECT_GT(source.last_index(), 0U);
}

}  // namespace
}  // namespace nbvscout::lms_emulator
