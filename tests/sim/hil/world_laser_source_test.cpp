// WorldLaserSource: the LMS emulator's scans are what the world's laser
// casts from the robot's sensor pose at the time of each scan, on hand-made
// worlds.
#include "sim/hil/world_laser_source.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "sim/world/diff_drive_robot.hpp"
#include "sim/world/robot_scan_source.hpp"
#include "sim/world/simulated_laser.hpp"
#include "tests/support/worlds.hpp"

namespace nbvscout::hil {
namespace {

constexpr double kPi = std::numbers::pi;

// The LMS emulator's geometry of a 180 deg scan at 0.5 deg (361 beams).
constexpr lms_emulator::BeamGeometry kLms180{-kPi / 2, kPi / 360.0, 361};

world::LaserParams noise_free() {
  world::LaserParams p;
  p.range_sigma_m = 0.0;
  p.incidence_limit_rad = kPi / 2;  // no grazing dropouts
  return p;
}

class WorldLaserSourceTest : public ::testing::Test {
 protected:
  // Room [0, 6] x [0, 4] with a pillar [4, 4.5] x [2.5, 3] (a clockwise hole).
  WorldLaserSourceTest() {
    std::vector<world::Ring> rings{world::test::box(0, 0, 6, 4), {{4, 2.5}, {4, 3}, {4.5, 3}, {4.5, 2.5}}};
    plan_ = world::FloorPlan::from_rings(rings, "room with a pillar", 0.5);
  }
  world::FloorPlan plan_;
};

TEST_F(WorldLaserSourceTest, CastsTheRangesTheWorldSaysFromTheRobotsPose) {
  world::SimulatedLaser laser(plan_.index(), noise_free());
  world::DiffDriveRobot robot(plan_, 0.25);
  ASSERT_EQ(robot.place({2.0, 1.5, 0.3}), world::PlaceStatus::kOk);
  world::RobotScanSource robot_laser(robot, laser, {});
  WorldLaserSource source(robot_laser);
  std::vector<float> ranges(kLms180.beams);
  ASSERT_TRUE(source.scan_at(0.5, kLms180, ranges));
  std::size_t hits = 0;
  for (std::size_t i = 0; i < ranges.size(); ++i) {
    const double bearing = kLms180.angle_min + static_cast<double>(i) * kLms180.increment;
    const world::RayHit truth = laser.exact({2.0, 1.5, 0.3}, bearing);
    ASSERT_EQ(truth.hit, std::isfinite(ranges[i])) << "beam " << i;
    if (!truth.hit) continue;
    ++hits;
    EXPECT_NEAR(ranges[i], truth.range, 1e-5) << "beam " << i;
  }
  EXPECT_EQ(hits, ranges.size());  // every wall is within 8 m
  EXPECT_EQ(source.scans(), 1U);
  EXPECT_NEAR(source.last_pose().x, 2.0, 1e-12);
  EXPECT_NEAR(source.last_pose().theta, 0.3, 1e-12);
  EXPECT_DOUBLE_EQ(source.last_t_s(), 0.5);
}

TEST_F(WorldLaserSourceTest, HandMeasuredRangesFacingEast) {
  world::SimulatedLaser laser(plan_.index(), noise_free());
  world::DiffDriveRobot robot(plan_, 0.25);
  ASSERT_EQ(robot.place({2.0, 1.5, 0.0}), world::PlaceStatus::kOk);
  world::RobotScanSource robot_laser(robot, laser, {});
  WorldLaserSource source(robot_laser);
  std::vector<float> ranges(kLms180.beams);
  ASSERT_TRUE(source.scan_at(0.0, kLms180, ranges));
  EXPECT_NEAR(ranges[0], 1.5, 1e-5);    // right: the wall y = 0
  EXPECT_NEAR(ranges[180], 4.0, 1e-5);  // ahead: the wall x = 6
  EXPECT_NEAR(ranges[360], 2.5, 1e-5);  // left: the wall y = 4
  // 45 deg left: the wall y = 4 at (4.5, 4); the ray passes y = 2.5..3 at
  // x = 3..3.5, west of the pillar.
  EXPECT_NEAR(ranges[270], 2.5 * std::sqrt(2.0), 1e-5);
  // The beam aimed at (4, 2.75) meets the pillar's west face x = 4.
  const double b = std::atan2(1.25, 2.0);
  const auto i = static_cast<std::size_t>(std::lround((b - kLms180.angle_min) / kLms180.increment));
  const double bi = kLms180.angle_min + static_cast<double>(i) * kLms180.increment;
  const double y_at_face = 1.5 + 2.0 * std::tan(bi);
  ASSERT_GT(y_at_face, 2.5);
  ASSERT_LT(y_at_face, 3.0);
  EXPECT_NEAR(ranges[i], 2.0 / std::cos(bi), 1e-5);
}

TEST_F(WorldLaserSourceTest, TheSensorMountIsApplied) {
  world::SimulatedLaser laser(plan_.index(), noise_free());
  world::DiffDriveRobot robot(plan_, 0.25);
  ASSERT_EQ(robot.place({2.0, 1.5, 0.0}), world::PlaceStatus::kOk);
  const core::Pose2 mount{0.1, -0.05, kPi / 2};  // looking left, 10 cm ahead
  world::RobotScanSource robot_laser(robot, laser, mount);
  WorldLaserSource source(robot_laser);
  std::vector<float> ranges(kLms180.beams);
  ASSERT_TRUE(source.scan_at(0.0, kLms180, ranges));
  EXPECT_NEAR(ranges[180], 4.0 - 1.45, 1e-5);  // ahead of the sensor: y = 4 from y = 1.45
  EXPECT_NEAR(ranges[0], 6.0 - 2.1, 1e-5);     // its right: x = 6 from x = 2.1
  EXPECT_NEAR(source.last_pose().x, 2.1, 1e-12);
  EXPECT_NEAR(source.last_pose().y, 1.45, 1e-12);
}

TEST_F(WorldLaserSourceTest, EachScanIsTakenWhereTheRobotIsWhenItIsTaken) {
  world::SimulatedLaser laser(plan_.index(), noise_free());
  world::DiffDriveRobot robot(plan_, 0.25);
  ASSERT_EQ(robot.place({1.0, 1.0, 0.0}), world::PlaceStatus::kOk);
  world::RobotScanSource robot_laser(robot, laser, {});
  WorldLaserSource source(robot_laser);
  std::vector<float> ranges(kLms180.beams);
  ASSERT_TRUE(source.scan_at(0.0, kLms180, ranges));
  EXPECT_NEAR(ranges[180], 5.0, 1e-5);
  ASSERT_EQ(robot.step(0.5, 0.0, 1.0), world::MoveStatus::kMoved);  // 0.5 m east
  ASSERT_TRUE(source.scan_at(1.0, kLms180, ranges));
  EXPECT_NEAR(ranges[180], 4.5, 1e-5);
  EXPECT_NEAR(ranges[0], 1.0, 1e-5);
  EXPECT_NEAR(source.last_pose().x, 1.5, 1e-9);
  EXPECT_EQ(source.scans(), 2U);
}

TEST_F(WorldLaserSourceTest, NoiseIsTheConfiguredSigma) {
  world::LaserParams p = noise_free();
  p.range_sigma_m = 0.01;
  world::SimulatedLaser laser(plan_.index(), p);
  world::DiffDriveRobot robot(plan_, 0.25);
  ASSERT_EQ(robot.place({2.0, 1.5, 0.3}), world::PlaceStatus::kOk);
  world::RobotScanSource robot_laser(robot, laser, {});
  WorldLaserSource source(robot_laser);
  std::vector<float> ranges(kLms180.beams);
  double sum = 0.0;
  double sum2 = 0.0;
  std::size_t n = 0;
  for (int scan = 0; scan < 20; ++scan) {
    ASSERT_TRUE(source.scan_at(scan * 0.0267, kLms180, ranges));
    for (std::size_t i = 0; i < ranges.size(); ++i) {
      const world::RayHit truth =
          laser.exact({2.0, 1.5, 0.3}, kLms180.angle_min + static_cast<double>(i) * kLms180.increment);
      if (!truth.hit || !std::isfinite(ranges[i])) continue;
      const double e = ranges[i] - truth.range;
      EXPECT_LT(std::abs(e), 0.06) << "beam " << i;  // 6 sigma
      sum += e;
      sum2 += e * e;
      ++n;
    }
  }
  ASSERT_GT(n, 7000U);
  const double mean = sum / static_cast<double>(n);
  const double sigma = std::sqrt(sum2 / static_cast<double>(n) - mean * mean);
  EXPECT_NEAR(mean, 0.0, 0.001);
  EXPECT_NEAR(sigma, 0.01, 0.0005);
}

TEST_F(WorldLaserSourceTest, The100DegreeVariantAndBadRequests) {
  world::SimulatedLaser laser(plan_.index(), noise_free());
  world::DiffDriveRobot robot(plan_, 0.25);
  ASSERT_EQ(robot.place({2.0, 1.5, 0.0}), world::PlaceStatus::kOk);
  world::RobotScanSource robot_laser(robot, laser, {});
  WorldLaserSource source(robot_laser);
  const double fov = 100.0 * kPi / 180.0;
  const lms_emulator::BeamGeometry g{-fov / 2, fov / 200.0, 201};
  std::vector<float> ranges(g.beams);
  ASSERT_TRUE(source.scan_at(0.0, g, ranges));
  EXPECT_NEAR(ranges[100], 4.0, 1e-5);
  EXPECT_NEAR(ranges[0], 1.5 / std::sin(fov / 2), 1e-5);  // 50 deg right meets y = 0
  std::vector<float> short_buffer(100);
  EXPECT_FALSE(source.scan_at(0.0, g, short_buffer));
  EXPECT_FALSE(source.scan_at(0.0, {0.0, 0.0, 0}, ranges));
  EXPECT_EQ(source.bad_requests(), 2U);
  EXPECT_EQ(source.scans(), 1U);
}

}  // namespace
}  // namespace nbvscout::hil
