// Alignment on hand-made scenes: a known transform recovered from a poor
// prior, and the degenerate directions: a corridor (odometry and endpoints),
// a corridor whose short door frame fixes the along component better than
// odometry (not degenerate), a single wall, and a corner that is not
// degenerate.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "offboard/layout/layout_builder.hpp"
#include "tests/support/scene.hpp"

namespace nbvscout::layout {
namespace {

using test::Scene;

using test::long_corridor;
using test::room_with_features;

struct Result {
  AlignmentResult alignment;
  core::Pose2 truth;
};

// Merges view A at its true pose, then aligns view B from `prior`.
Result align_second_view(const Scene& scene, const core::Pose2& a, const core::Pose2& b, const core::Pose2& prior,
                         double noise_m = 0.01) {
  LayoutParams params;
  std::mt19937 rng(7);
  test::ScanSpec spec;
  spec.noise_sigma_m = noise_m;
  LayoutBuilder builder(params);
  (void)builder.add_at(test::local_model(scene, a, params, spec, &rng), a, false);
  const StepReport r = builder.add_at(test::local_model(scene, b, params, spec, &rng), prior, true);
  EXPECT_TRUE(r.aligned);
  return Result{r.alignment, b};
}

TEST(Alignment, RecoversAKnownTransformFromAPoorPrior) {
  const core::Pose2 a{0.0, 0.0, 0.0};
  const core::Pose2 b{0.8, 0.3, 0.35};
  const core::Pose2 prior{b.x + 0.25, b.y - 0.2, b.theta - 7.0 * kDegree};
  const Result r = align_second_view(room_with_features(), a, b, prior);
  ASSERT_TRUE(r.alignment.reliable) << r.alignment.reason;
  EXPECT_FALSE(r.alignment.parallel);
  EXPECT_NEAR(r.alignment.pose.x, b.x, 0.015);
  EXPECT_NEAR(r.alignment.pose.y, b.y, 0.015);
  EXPECT_NEAR(r.alignment.pose.theta, b.theta, 0.3 * kDegree);
  EXPECT_GT(r.alignment.quality, 0.5);
  EXPECT_LT(r.alignment.rms_m, 0.02);
}

TEST(Alignment, RandomPairsFindARotationFarFromThePrior) {
  // 25 deg off: refining the prior alone cannot get there (match_angle is 5 deg).
  const core::Pose2 a{0.0, 0.0, 0.0};
  const core::Pose2 b{0.5, -0.2, -0.3};
  const core::Pose2 prior{b.x - 0.3, b.y + 0.3, b.theta + 25.0 * kDegree};
  const Result r = align_second_view(room_with_features(), a, b, prior);
  ASSERT_TRUE(r.alignment.reliable) << r.alignment.reason;
  EXPECT_NEAR(r.alignment.pose.x, b.x, 0.015);
  EXPECT_NEAR(r.alignment.pose.y, b.y, 0.015);
  EXPECT_NEAR(r.alignment.pose.theta, b.theta, 0.3 * kDegree);
  EXPECT_GT(r.alignment.hypotheses, 1U);
}

TEST(Alignment, NothingInCommonIsUnreliableAndKeepsThePrior) {
  Scene first;
  first.walls.push_back({{4.0, -3.0}, {4.0, 3.0}});
  Scene elsewhere;  // B sees only a wall the layout never saw, far from A's
  elsewhere.walls.push_back({{4.0, -3.0}, {4.0, 3.0}});
  elsewhere.walls.push_back({{-20.0, 10.0}, {-20.0, 4.0}});
  LayoutParams params;
  LayoutBuilder builder(params);
  (void)builder.add_at(test::local_model(first, core::Pose2{}, params), core::Pose2{}, false);
  const core::Pose2 prior{-19.0, 7.0, std::numbers::pi};
  const StepReport r = builder.add_at(test::local_model(elsewhere, core::Pose2{-19.0, 7.0, std::numbers::pi}, params), prior, true);
  EXPECT_FALSE(r.alignment.reliable);
  EXPECT_FALSE(r.alignment.reason.empty());
  EXPECT_DOUBLE_EQ(r.alignment.pose.x, prior.x);
  EXPECT_DOUBLE_EQ(r.alignment.pose.y, prior.y);
  EXPECT_FALSE(builder.model().path.back().reliable);
}

TEST(Alignment, ParallelCorridorTakesTheAlongComponentFromOdometry) {
  const core::Pose2 a{0.0, 0.0, 0.0};
  const core::Pose2 b{0.7, 0.1, 0.02};
  const core::Pose2 prior{b.x + 0.15, b.y - 0.08, b.theta + 3.0 * kDegree};
  const Result r = align_second_view(long_corridor(), a, b, prior);
  ASSERT_TRUE(r.alignment.reliable) << r.alignment.reason;
  EXPECT_TRUE(r.alignment.parallel);
  EXPECT_EQ(r.alignment.along, AlongSource::kOdometry);
  // Across the corridor and in rotation the walls decide; along it, odometry.
  EXPECT_NEAR(r.alignment.pose.y, b.y, 0.015);
  EXPECT_NEAR(r.alignment.pose.theta, b.theta, 0.3 * kDegree);
  EXPECT_NEAR(r.alignment.pose.x, prior.x, 0.02);
}

// A corridor whose left wall has an opening from x = 3 to 4, and a far wall
// seen through it.
Scene corridor_with_opening() {
  Scene s;
  s.walls.push_back({{-30.0, -1.0}, {30.0, -1.0}});
  s.walls.push_back({{3.0, 1.0}, {-30.0, 1.0}});
  s.walls.push_back({{30.0, 1.0}, {4.0, 1.0}});
  s.walls.push_back({{30.0, 6.0}, {-30.0, 6.0}});
  return s;
}

TEST(Alignment, ParallelCorridorTakesTheAlongComponentFromRealEnds) {
  const Scene s = corridor_with_opening();
  // Close to the opening, so its ends are seen with beams ~2 cm apart.
  const core::Pose2 a{2.0, 0.0, 0.0};
  const core::Pose2 b{2.6, 0.05, 0.0};
  const core::Pose2 prior{b.x + 0.15, b.y - 0.05, b.theta - 2.0 * kDegree};
  const Result r = align_second_view(s, a, b, prior);
  ASSERT_TRUE(r.alignment.reliable) << r.alignment.reason;
  EXPECT_TRUE(r.alignment.parallel);
  EXPECT_EQ(r.alignment.along, AlongSource::kEndpoints);
  EXPECT_NEAR(r.alignment.pose.x, b.x, 0.02);
  EXPECT_NEAR(r.alignment.pose.y, b.y, 0.015);
  EXPECT_NEAR(r.alignment.pose.theta, b.theta, 0.3 * kDegree);
}

// View A is merged at its true pose in scene `seen_a`, then view B, taken in
// `seen_b`, is aligned from `prior` (the two scenes differ where the layout
// and the new view disagree).
AlignmentResult align_across(const Scene& seen_a, const Scene& seen_b, const core::Pose2& a, const core::Pose2& b,
                             const core::Pose2& prior, LayoutParams params = {}, std::size_t beams = 181,
                             double translation_sigma_m = 0.0) {
  std::mt19937 rng(7);
  test::ScanSpec spec;
  spec.beams = beams;
  spec.noise_sigma_m = 0.01;
  LayoutBuilder builder(params);
  (void)builder.add_at(test::local_model(seen_a, a, params, spec, &rng), a, false);
  const StepReport r =
      builder.add_at(test::local_model(seen_b, b, params, spec, &rng), prior, true, translation_sigma_m);
  EXPECT_TRUE(r.aligned);
  return r.alignment;
}

Scene corridor_without_features() {
  Scene s;
  s.walls.push_back({{-30.0, -1.2}, {30.0, -1.2}});
  s.walls.push_back({{30.0, 1.4}, {-30.0, 1.4}});
  return s;
}

Scene corridor_with_door_frame() {
  Scene s;
  s.walls.push_back({{-30.0, -1.0}, {30.0, -1.0}});
  s.walls.push_back({{30.0, 1.0}, {-30.0, 1.0}});
  s.walls.push_back({{2.0, -1.0}, {2.0, -0.8}});  // a 20 cm door frame on the right wall
  return s;
}

TEST(Alignment, ADoorFrameThatFixesTheCorridorBetterThanOdometryDecides) {
  // A 2 m corridor and a 20 cm door frame: the frame's face gives the along
  // direction about 0.19 m of perpendicular length, which known to the 5 cm
  // matching tolerance places the robot along the corridor to 11 cm, better
  // than odometry's 15 cm sigma. Odometry is 10 cm wrong along it: the
  // frame must decide, the walls across and in rotation. (Endpoints are
  // off, so that only the lines and odometry compete; the scans have 361
  // beams, to see the frame.)
  const core::Pose2 a{0.0, 0.0, 0.0};
  const core::Pose2 b{0.7, 0.1, 0.02};
  const core::Pose2 prior{b.x + 0.1, b.y - 0.06, b.theta + 2.0 * kDegree};
  LayoutParams params;
  params.align.use_endpoints = false;
  const AlignmentResult r = align_across(corridor_with_door_frame(), corridor_with_door_frame(), a, b, prior, params, 361);
  ASSERT_TRUE(r.reliable) << r.reason;
  EXPECT_FALSE(r.parallel);
  EXPECT_EQ(r.along, AlongSource::kLines);
  EXPECT_NEAR(r.pose.x, b.x, 0.015);
  EXPECT_NEAR(r.pose.y, b.y, 0.015);
  EXPECT_NEAR(r.pose.theta, b.theta, 0.3 * kDegree);
}

TEST(Alignment, TwoParallelWallsOverrideAWrongAlongHypothesisWithOdometry) {
  // A pure corridor: every hypothesis' along component is a guess (here the
  // refinement starts from the prior and from pairs that cannot exist), so
  // the along component is odometry's exactly, across and rotation the
  // walls', with odometry 12 cm wrong along and 8 cm across.
  const core::Pose2 a{0.0, 0.0, 0.0};
  const core::Pose2 b{0.9, -0.2, -0.03};
  const core::Pose2 prior{b.x - 0.12, b.y + 0.08, b.theta + 2.5 * kDegree};
  LayoutParams params;
  params.align.use_endpoints = false;
  const AlignmentResult r = align_across(corridor_without_features(), corridor_without_features(), a, b, prior, params);
  ASSERT_TRUE(r.reliable) << r.reason;
  EXPECT_TRUE(r.parallel);
  EXPECT_EQ(r.along, AlongSource::kOdometry);
  EXPECT_NEAR(r.pose.x, prior.x, 0.005);
  EXPECT_NEAR(r.pose.y, b.y, 0.015);
  EXPECT_NEAR(r.pose.theta, b.theta, 0.3 * kDegree);
}

TEST(Alignment, ASingleWallTakesTheAlongComponentFromOdometry) {
  Scene s;
  s.walls.push_back({{30.0, 1.2}, {-30.0, 1.2}});
  const core::Pose2 a{0.0, 0.0, 0.0};
  const core::Pose2 b{0.6, -0.1, -0.03};
  const core::Pose2 prior{b.x - 0.12, b.y + 0.07, b.theta - 2.5 * kDegree};
  const AlignmentResult r = align_across(s, s, a, b, prior);
  ASSERT_TRUE(r.reliable) << r.reason;
  EXPECT_TRUE(r.parallel);
  EXPECT_EQ(r.along, AlongSource::kOdometry);
  EXPECT_NEAR(r.pose.x, prior.x, 0.01);
  EXPECT_NEAR(r.pose.y, b.y, 0.015);
  EXPECT_NEAR(r.pose.theta, b.theta, 0.3 * kDegree);
}

TEST(Alignment, AWellConstrainedCornerIsNotDegenerateAndTheLinesDecide) {
  Scene s;
  s.walls.push_back({{-2.0, -3.0}, {4.0, -3.0}});
  s.walls.push_back({{4.0, -3.0}, {4.0, 3.0}});
  const core::Pose2 a{0.0, 0.0, -0.3};
  const core::Pose2 b{0.5, 0.2, -0.25};
  const core::Pose2 prior{b.x + 0.12, b.y - 0.1, b.theta + 3.0 * kDegree};
  const AlignmentResult r = align_across(s, s, a, b, prior);
  ASSERT_TRUE(r.reliable) << r.reason;
  EXPECT_FALSE(r.parallel);
  EXPECT_EQ(r.along, AlongSource::kLines);
  EXPECT_NEAR(r.pose.x, b.x, 0.015);
  EXPECT_NEAR(r.pose.y, b.y, 0.015);
  EXPECT_NEAR(r.pose.theta, b.theta, 0.3 * kDegree);
}

TEST(Alignment, ParallelCorridorWeighsRealEndsAndOdometryByTheirUncertainties) {
  // The corridor with an opening of ParallelCorridorTakesTheAlongComponentFromRealEnds,
  // odometry 15 cm wrong along it, and real ends trusted no more than
  // odometry (endpoint_sigma_m = prior_translation_sigma_m): the along
  // component is their inverse-variance mean, strictly between the two
  // (n ends against odometry: 1/(n + 1) of odometry's error remains), not
  // the ends' alone. (Before the weighting, the ends set it alone: x 2.60.)
  const Scene s = corridor_with_opening();
  const core::Pose2 a{2.0, 0.0, 0.0};
  const core::Pose2 b{2.6, 0.05, 0.0};
  const core::Pose2 prior{b.x + 0.15, b.y - 0.05, b.theta - 2.0 * kDegree};
  LayoutParams params;
  params.align.endpoint_sigma_m = params.align.prior_translation_sigma_m;
  const AlignmentResult r = align_across(s, s, a, b, prior, params);
  ASSERT_TRUE(r.reliable) << r.reason;
  EXPECT_TRUE(r.parallel);
  EXPECT_GT(r.pose.x, b.x + 0.02);
  EXPECT_LT(r.pose.x, prior.x - 0.05);
  EXPECT_NEAR(r.pose.y, b.y, 0.015);
  EXPECT_NEAR(r.pose.theta, b.theta, 0.3 * kDegree);
}

TEST(Alignment, AStepsOwnOdometrySigmaWeighsItAgainstTheRealEnds) {
  // The corridor with an opening, odometry 4 cm wrong along it. With a whole
  // step's sigma (alignment.prior_translation_sigma_m, 15 cm) the real ends
  // decide; with the 5 mm of a turn in place (what ExplorationSession passes
  // between the stops of one view) odometry does, less a 1/(1 + 4 n) share
  // of its error per n ends of 3 cm.
  const Scene s = corridor_with_opening();
  const core::Pose2 a{2.0, 0.0, 0.0};
  const core::Pose2 b{2.6, 0.05, 0.0};
  const core::Pose2 prior{b.x + 0.04, b.y - 0.03, b.theta - 1.0 * kDegree};
  const AlignmentResult step = align_across(s, s, a, b, prior);
  ASSERT_TRUE(step.reliable) << step.reason;
  EXPECT_TRUE(step.parallel);
  EXPECT_EQ(step.along, AlongSource::kEndpoints);
  EXPECT_NEAR(step.pose.x, b.x, 0.02);
  const AlignmentResult turn = align_across(s, s, a, b, prior, LayoutParams{}, 181, 0.005);
  ASSERT_TRUE(turn.reliable) << turn.reason;
  EXPECT_TRUE(turn.parallel);
  EXPECT_EQ(turn.along, AlongSource::kOdometry);
  EXPECT_NEAR(turn.pose.x, prior.x, 0.01);
  EXPECT_NEAR(turn.pose.y, b.y, 0.015);
  EXPECT_NEAR(turn.pose.theta, b.theta, 0.3 * kDegree);
}

TEST(Alignment, AlignsWithTheSafeRegionsSolidEdgesAsThePaperDoes) {
  // P = the solid edges of F, instead of the views' polylines.
  const Scene scene = room_with_features();
  LayoutParams params;
  LayoutBuilder builder(params);
  const core::Pose2 a{0.0, 0.0, 0.0};
  const core::Pose2 b{0.7, -0.3, -0.25};
  (void)builder.add_at(test::local_model(scene, a, params), a, false);
  ModelAligner aligner(params.align);
  aligner.set_model(builder.model().region);
  const AlignmentResult r =
      aligner.align(test::local_model(scene, b, params), core::Pose2{b.x - 0.2, b.y + 0.15, b.theta + 6.0 * kDegree});
  ASSERT_TRUE(r.reliable) << r.reason;
  EXPECT_NEAR(r.pose.x, b.x, 0.015);
  EXPECT_NEAR(r.pose.y, b.y, 0.015);
  EXPECT_NEAR(r.pose.theta, b.theta, 0.3 * kDegree);
}

TEST(Alignment, ANotFinitePriorIsReportedAndNotMerged) {
  const Scene scene = room_with_features();
  LayoutParams params;
  LayoutBuilder builder(params);
  (void)builder.add_at(test::local_model(scene, core::Pose2{}, params), core::Pose2{}, false);
  const StepReport r =
      builder.add_at(test::local_model(scene, core::Pose2{}, params), core::Pose2{std::nan(""), 0.0, 0.0}, true);
  EXPECT_FALSE(r.alignment.reliable);
  EXPECT_FALSE(r.merged);
  EXPECT_EQ(builder.model().views.size(), 1U);
  EXPECT_TRUE(std::isfinite(builder.model().path.back().pose.x));
}

TEST(Alignment, OdometryIncrementsSeedTheBuilder) {
  // add() composes the previous estimate with the odometry increment, whatever
  // frame odometry is in: here it is rotated and shifted from the world.
  const Scene scene = room_with_features();
  LayoutParams params;
  LayoutBuilder builder(params);
  const core::Pose2 odo_frame{10.0, -4.0, 1.0};
  const core::Pose2 a{0.0, 0.0, 0.0};
  const core::Pose2 b{0.6, 0.2, 0.2};
  (void)builder.add(test::local_model(scene, a, params), odo_frame.compose(a));
  const StepReport r = builder.add(test::local_model(scene, b, params), odo_frame.compose(b));
  // The world frame is odometry's at the first position.
  const core::Pose2 expected = odo_frame.compose(b);
  EXPECT_NEAR(r.prior.x, expected.x, 1e-9);
  EXPECT_NEAR(r.prior.y, expected.y, 1e-9);
  ASSERT_TRUE(r.alignment.reliable) << r.alignment.reason;
  EXPECT_NEAR(r.alignment.pose.x, expected.x, 0.01);
  EXPECT_NEAR(r.alignment.pose.y, expected.y, 0.01);
  EXPECT_NEAR(r.alignment.pose.theta, expected.theta, 0.2 * kDegree);
  EXPECT_EQ(builder.model().path.size(), 2U);
  EXPECT_EQ(builder.model().views.size(), 2U);
}

}  // namespace
}  // namespace nbvscout::layout
