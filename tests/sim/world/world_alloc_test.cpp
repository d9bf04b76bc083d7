// The per-scan and per-step calls the emulators make (SimulatedLaser::cast,
// cast_regular, RobotScanSource::scan, DiffDriveRobot::step, collisions
// included) allocate nothing: every operator new in this binary is counted.
#include <gtest/gtest.h>

#include <memory>
#include <numbers>
#include <vector>

#include "sim/world/robot_scan_source.hpp"
#include "tests/support/heap_counter.hpp"
#include "tests/support/worlds.hpp"

namespace nbvscout::world {
namespace {

TEST(WorldAllocations, CounterSeesAllocations) {
  const std::size_t before = nbvscout::test::heap_allocations();
  auto probe = std::make_unique<int>(7);
  EXPECT_GT(nbvscout::test::heap_allocations(), before);
  EXPECT_EQ(*probe, 7);
}

TEST(WorldAllocations, ScansAndStepsAllocateNothing) {
  const std::vector<Ring> rings{test::two_rooms(1.0, 2.0), test::box(1.5, 1.2, 1.8, 1.8)};
  const FloorPlan plan = FloorPlan::from_rings(rings, "alloc");
  LaserParams p;
  p.grazing_dropout_probability = 0.5;
  auto laser = std::make_unique<SimulatedLaser>(plan.index(), p);
  DiffDriveRobot robot(plan, 0.3);
  ASSERT_EQ(robot.place({0.5, 0.5, 0.2}), PlaceStatus::kOk);
  RobotScanSource source(robot, *laser, {0.1, 0.0, 0.0});
  std::vector<float> ranges(361);
  std::vector<double> bearings(361);
  for (std::size_t i = 0; i < bearings.size(); ++i) bearings[i] = -std::numbers::pi / 2 + 0.5 * static_cast<double>(i) * std::numbers::pi / 180;
  const std::size_t before = nbvscout::test::heap_allocations();
  std::size_t collisions = 0;
  for (int i = 0; i < 300; ++i) {
    source.scan(-std::numbers::pi / 2, std::numbers::pi / 360, ranges);
    laser->cast(robot.pose(), bearings, ranges);
    collisions += robot.step(0.8, 0.6, 0.05) == MoveStatus::kCollision ? 1U : 0U;
  }
  EXPECT_EQ(nbvscout::test::heap_allocations(), before);
  EXPECT_GT(collisions, 0U);  // the collision path was taken too
  EXPECT_GT(laser->counters().returns, 1000U);
}

}  // namespace
}  // namespace nbvscout::world
