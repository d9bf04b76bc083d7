// Differential-drive kinematics, odometry integration and the velocity
// limiter on hand-computed cases.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "onboard/base/diff_drive_kinematics.hpp"
#include "onboard/base/odometry.hpp"
#include "onboard/base/velocity_limiter.hpp"

namespace nbvscout::base {
namespace {

BaseConfig config() {
  BaseConfig c;
  c.wheel_radius_m = 0.1;
  c.track_width_m = 0.4;
  c.counts_per_rev = 1000;
  c.gear_ratio = 10;
  return c;
}

TEST(Kinematics, WheelSpeedsAndBack) {
  DiffDriveKinematics k;
  k.configure(config());
  const WheelSpeeds w = k.wheels({0.5, 1.0});
  EXPECT_NEAR(w.left, 0.3, 1e-12);
  EXPECT_NEAR(w.right, 0.7, 1e-12);
  const Twist2D t = k.body({0.3, 0.7});
  EXPECT_NEAR(t.v, 0.5, 1e-12);
  EXPECT_NEAR(t.w, 1.0, 1e-12);
}

TEST(Kinematics, CountsFollowGearAndMounting) {
  DiffDriveKinematics k;
  k.configure(config());
  // One wheel revolution (0.2 pi m) is 1000 * 10 counts.
  EXPECT_NEAR(k.counts_per_metre(), 10000.0 / (0.2 * std::numbers::pi), 1e-9);
  EXPECT_EQ(k.to_drive_velocity(0.2 * std::numbers::pi, false), 10000);
  EXPECT_EQ(k.to_drive_velocity(0.2 * std::numbers::pi, true), -10000);
  EXPECT_NEAR(k.to_wheel(-10000, true), 0.2 * std::numbers::pi, 1e-12);
  EXPECT_EQ(k.to_drive_velocity(1e12, false), 2147483647) << "saturates";
}

TEST(Odometry, StraightLineAndInPlaceTurn) {
  DiffDriveKinematics k;
  k.configure(config());
  Odometry o;
  o.configure(k, false, true);
  o.update(5, -7);  // reference only
  EXPECT_NEAR(o.pose().x, 0.0, 1e-12);
  const auto one_metre = static_cast<std::int32_t>(std::lround(k.counts_per_metre()));
  o.update(5 + one_metre, -7 - one_metre);  // right drive is mirrored
  EXPECT_NEAR(o.pose().x, 1.0, 1e-4);
  EXPECT_NEAR(o.pose().y, 0.0, 1e-12);
  EXPECT_NEAR(o.pose().theta, 0.0, 1e-12);
  // Quarter turn in place: each wheel 0.1 pi m, the left backward.
  const auto arc = static_cast<std::int32_t>(std::lround(k.counts_per_metre() * 0.1 * std::numbers::pi));
  o.update(5 + one_metre - arc, -7 - one_metre - arc);
  EXPECT_NEAR(o.pose().theta, std::numbers::pi / 2, 1e-4);
  EXPECT_NEAR(o.pose().x, 1.0, 1e-4);
}

TEST(Odometry, ArcMatchesTheCircle) {
  DiffDriveKinematics k;
  k.configure(config());
  Odometry o;
  o.configure(k, false, false);
  // Radius 1 m around (0, 1): wheels on radii 0.8 and 1.2, a quarter circle in 100 steps.
  o.update(0, 0);
  double left = 0;
  double right = 0;
  for (int i = 1; i <= 100; ++i) {
    left = k.counts_per_metre() * 0.8 * std::numbers::pi / 2 * i / 100.0;
    right = k.counts_per_metre() * 1.2 * std::numbers::pi / 2 * i / 100.0;
    o.update(static_cast<std::int32_t>(std::lround(left)), static_cast<std::int32_t>(std::lround(right)));
  }
  EXPECT_NEAR(o.pose().x, 1.0, 1e-3);
  EXPECT_NEAR(o.pose().y, 1.0, 1e-3);
  EXPECT_NEAR(o.pose().theta, std::numbers::pi / 2, 1e-3);
}

TEST(Odometry, PositionCounterWrapIsASmallStep) {
  DiffDriveKinematics k;
  k.configure(config());
  Odometry o;
  o.configure(k, false, false);
  o.update(2147483600, 2147483600);
  o.update(-2147483596, -2147483596);  // +100 counts through the int32 wrap
  EXPECT_NEAR(o.pose().x, 100.0 / k.counts_per_metre(), 1e-9);
}

TEST(VelocityLimiter, ClampsRampsAndKeepsCurvature) {
  BaseConfig c = config();
  c.max_linear_speed_mps = 0.5;
  c.max_angular_speed_radps = 1.0;
  c.max_linear_accel_mps2 = 1.0;
  c.max_angular_accel_radps2 = 2.0;
  c.max_wheel_speed_mps = 10.0;
  VelocityLimiter l;
  l.configure(c);
  Twist2D out = l.apply({2.0, 0.0}, 0.02);
  EXPECT_NEAR(out.v, 0.02, 1e-12);  // ramp
  for (int i = 0; i < 100; ++i) out = l.apply({2.0, 5.0}, 0.02);
  EXPECT_NEAR(out.v, 0.5, 1e-12);  // clamp
  EXPECT_NEAR(out.w, 1.0, 1e-12);
  for (int i = 0; i < 10; ++i) out = l.apply({0.0, 0.0}, 0.02);
  EXPECT_NEAR(out.v, 0.3, 1e-9);  // braking at the same ramp
  EXPECT_NEAR(out.w, 0.6, 1e-9);

  c.max_wheel_speed_mps = 0.4;
  VelocityLimiter wheel;
  wheel.configure(c);
  wheel.reset({0.5, 1.0});
  out = wheel.apply({0.5, 1.0}, 0.02);
  // |v| + |w| * track/2 = 0.7 > 0.4: both scaled by 4/7, curvature v/w kept.
  EXPECT_NEAR(out.v / out.w, 0.5, 1e-9);
  EXPECT_NEAR(out.v + out.w * 0.2, 0.4, 1e-9);
}

}  // namespace
}  // namespace nbvscout::base
