// Figures of the onboard protective stop's field check (one scan):
//   BM_FieldStraight  a 361-beam 180 deg scan of a room 2 m around the
//                     robot, driving straight at 0.3 m/s: to_robot_frame
//                     plus the check, per scan.
//   BM_FieldArc       the same scan on an arc (v 0.3 m/s, w 0.5 rad/s): one
//                     atan2 per beam.
// Run: build/release/bench/protective_field_bench
#include <benchmark/benchmark.h>

#include <array>
#include <cmath>
#include <numbers>

#include "onboard/safety/protective_field.hpp"

namespace {

using namespace nbvscout;

core::Scan room_scan() {
  core::Scan s;
  s.count = 361;
  s.angle_min = static_cast<float>(-std::numbers::pi / 2.0);
  s.angle_increment = static_cast<float>(std::numbers::pi / 360.0);
  for (std::size_t i = 0; i < s.count; ++i) {
    const double b = s.bearing(i);
    // A square room, walls 2 m away: the range to the nearest wall along b.
    const double c = std::abs(std::cos(b));
    const double sn = std::abs(std::sin(b));
    s.range[i] = static_cast<float>(2.0 / std::max(c, sn));
  }
  return s;
}

void run(benchmark::State& state, base::Twist2D twist) {
  safety::ProtectiveField field;
  if (field.configure({0.25, 1.0, 0.05}) != safety::ProtectiveField::ConfigResult::kOk) {
    state.SkipWithError("configure");
    return;
  }
  const core::Scan scan = room_scan();
  std::array<core::Vec2, core::kMaxBeams> points{};
  for (auto _ : state) {
    const std::size_t n = safety::to_robot_frame(scan, core::Pose2{}, points);
    const safety::FieldCheck c = field.check(std::span<const core::Vec2>(points.data(), n), twist, twist, 0.066);
    benchmark::DoNotOptimize(c);
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()) * scan.count);
}

void BM_FieldStraight(benchmark::State& state) { run(state, base::Twist2D{0.3, 0.0}); }
void BM_FieldArc(benchmark::State& state) { run(state, base::Twist2D{0.3, 0.5}); }

BENCHMARK(BM_FieldStraight);
BENCHMARK(BM_FieldArc);

}  // namespace

BENCHMARK_MAIN();
