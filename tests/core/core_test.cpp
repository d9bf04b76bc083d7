// core/: the pose algebra, the angle wraps at their ends, and the fixed
// sizes the onboard code relies on (CAN frame, scan capacity).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <type_traits>

#include "core/angle.hpp"
#include "core/can_frame.hpp"
#include "core/line_crossing.hpp"
#include "core/pose2.hpp"
#include "core/pose_trig.hpp"
#include "core/scan.hpp"
#include "core/vec2.hpp"

namespace nbvscout::core {
namespace {

constexpr double kPi = std::numbers::pi;

TEST(Pose2, ComposeInverseAndBetween) {
  const Pose2 a{1.0, 2.0, 0.5};
  const Pose2 b{-0.3, 0.7, -2.0};
  const Pose2 ab = a.compose(b);
  const Vec2 p{0.4, -1.1};
  const Vec2 direct = ab.apply(p);
  const Vec2 twice = a.apply(b.apply(p));
  EXPECT_NEAR(direct.x, twice.x, 1e-12);
  EXPECT_NEAR(direct.y, twice.y, 1e-12);
  const Pose2 back = a.between(ab);
  EXPECT_NEAR(back.x, b.x, 1e-12);
  EXPECT_NEAR(back.y, b.y, 1e-12);
  EXPECT_NEAR(back.theta, b.theta, 1e-12);
  const Pose2 id = a.compose(a.inverse());
  EXPECT_NEAR(id.x, 0.0, 1e-12);
  EXPECT_NEAR(id.theta, 0.0, 1e-12);
  EXPECT_NEAR(std::abs(wrap_angle(3.0 * std::numbers::pi)), std::numbers::pi, 1e-12);
  EXPECT_NEAR(wrap_angle(2.5 * std::numbers::pi), 0.5 * std::numbers::pi, 1e-12);
  const PoseTrig t(a);
  EXPECT_NEAR(t.apply(p).x, a.apply(p).x, 1e-12);
}

TEST(Angle, HalfOpenWrapIsMinusPiExclusive) {
  EXPECT_DOUBLE_EQ(wrap_angle_half_open(-kPi), kPi);
  EXPECT_DOUBLE_EQ(wrap_angle_half_open(kPi), kPi);
  EXPECT_DOUBLE_EQ(wrap_angle_half_open(3.0 * kPi), kPi);
  EXPECT_NEAR(wrap_angle_half_open(-2.5 * kPi), -0.5 * kPi, 1e-12);
  EXPECT_DOUBLE_EQ(wrap_angle_half_open(0.25), 0.25);
}

TEST(Angle, FastWrapAgreesWithTheHalfOpenWrapWithinAFewTurns) {
  for (double a = -5.0 * kPi; a <= 5.0 * kPi; a += 0.173) {
    const double f = wrap_angle_fast(a);
    EXPECT_GT(f, -kPi) << a;
    EXPECT_LE(f, kPi) << a;
    EXPECT_NEAR(f, wrap_angle_half_open(a), 1e-12) << a;
  }
  EXPECT_DOUBLE_EQ(wrap_angle_fast(-kPi), kPi);
}

TEST(Angle, PositiveWrapStaysInOneTurnFromZero) {
  EXPECT_DOUBLE_EQ(wrap_angle_positive(0.0), 0.0);
  EXPECT_NEAR(wrap_angle_positive(-0.5 * kPi), 1.5 * kPi, 1e-12);
  EXPECT_NEAR(wrap_angle_positive(4.5 * kPi), 0.5 * kPi, 1e-12);
  EXPECT_LT(wrap_angle_positive(-1e-300), kTwoPi + 1e-12);
}

TEST(LineCrossing, GivesTheParametersAlongTheRayAndTheSegment) {
  // A ray from the origin along x, and a wall from (2, -1) to (2, 3): it is
  // met at t = 2 (twice the ray's direction length 1), a quarter along the wall.
  const auto c = line_crossing({0.0, 0.0}, {1.0, 0.0}, {2.0, -1.0}, {2.0, 3.0});
  ASSERT_TRUE(c.has_value());
  EXPECT_NEAR(c->t, 2.0, 1e-12);
  EXPECT_NEAR(c->s, 0.25, 1e-12);
  EXPECT_NEAR(c->den, 4.0, 1e-12);  // cross(d, b - a): head-on, |den| = |d| |b - a|
  // t is in units of d: a direction twice as long meets it at t = 1.
  EXPECT_NEAR(line_crossing({0.0, 0.0}, {2.0, 0.0}, {2.0, -1.0}, {2.0, 3.0})->t, 1.0, 1e-12);
  // Behind the ray and off the segment the parameters say so; the caller bounds them.
  const auto behind = line_crossing({3.0, 5.0}, {1.0, 0.0}, {2.0, -1.0}, {2.0, 3.0});
  ASSERT_TRUE(behind.has_value());
  EXPECT_NEAR(behind->t, -1.0, 1e-12);
  EXPECT_NEAR(behind->s, 1.5, 1e-12);
  // At 30 deg of incidence from the wall's normal, |den| / |e| is cos 30 deg.
  const auto oblique = line_crossing({0.0, 0.0}, polar(1.0, kPi / 6.0), {2.0, -1.0}, {2.0, 3.0});
  ASSERT_TRUE(oblique.has_value());
  EXPECT_NEAR(std::abs(oblique->den) / 4.0, std::cos(kPi / 6.0), 1e-12);
  // Parallel lines have no crossing, even when they overlap.
  EXPECT_FALSE(line_crossing({0.0, 0.0}, {1.0, 0.0}, {1.0, 0.0}, {3.0, 0.0}).has_value());
  EXPECT_FALSE(line_crossing({0.0, 0.0}, {1.0, 1.0}, {1.0, 0.0}, {2.0, 1.0}).has_value());
}

TEST(Vocabulary, OnboardValueTypesKeepTheirFixedSizes) {
  static_assert(std::is_trivially_copyable_v<CanFrame>);
  EXPECT_EQ(sizeof(CanFrame), 16U);
  EXPECT_EQ(Scan::capacity(), kMaxBeams);
  Scan s;
  s.angle_min = static_cast<float>(-0.5 * kPi);
  s.angle_increment = static_cast<float>(kPi / 180.0);
  EXPECT_NEAR(s.bearing(90), 0.0, 1e-6);
  EXPECT_TRUE(std::isnan(sanitize_range(-1.0, 0.0, 80.0)));
  EXPECT_FLOAT_EQ(sanitize_range(2.5, 0.0, 80.0), 2.5F);
  EXPECT_TRUE(std::isnan(sanitize_range(std::nan(""), 0.0, 80.0)));
  EXPECT_TRUE(std::isnan(sanitize_range(0.05, 0.1, 80.0)));
  // At or beyond the maximum: no object within range (REP-117 +inf), not invalid.
  s.count = 2;
  s.range[0] = sanitize_range(80.0, 0.0, 80.0);
  s.range[1] = sanitize_range(std::numeric_limits<double>::infinity(), 0.0, 80.0);
  EXPECT_TRUE(s.beyond(0) && s.beyond(1));
  EXPECT_FALSE(s.valid(0) || s.valid(1));
}

}  // namespace
}  // namespace nbvscout::core
