// Issue 16, item 1: the benchmark runs the production loop. The same
// floor plan (the shipped office), start and seeds are explored twice:
// once hardware in the loop (nbvscout-sim, nbvscout-onboard and
// nbvscout-nbv as real processes, in real time) and once by
// nbvscout-bench-explore's simulated robot in fast simulated time, both
// with nbvscout-nbv's planner settings (config/planner.yaml).
// Both choose their sensing positions with the same ExplorationSession on
// layouts built from the same onboard fitter's polylines, so the first
// three sensing positions (the power-on pose and the first two planned
// views, in F's frame, the odometry frame at power-on) must agree within
// 0.2 m. nbvscout-nbv writes its positions into report.json
// (sensing_positions).
//
// Why the lasers are noise-free and the planner is nearest-frontier:
// - The HIL's LMS emulator draws its noise for every scan it streams (37.5
//   scans/s, at wall-clock moments), the benchmark only for the scans it
//   uses, so no seed gives the two the same draws (the benchmark alone,
//   laser seeds 1 to 5: its second view spreads over 0.7 m).
// - The NBV planner's choice is the argmax of sampled gain estimates, and
//   near-ties metres apart flip with the smallest change of F: noise-free,
//   the benchmark alone moves its third view by 1 to 3 m when the start is
//   moved by 1 mm or turned by 1 mrad, less than the HIL's view stops
//   differ from the simulated robot's. The frontier baselines' goals are
//   continuous in F (the same perturbations move them by at most 0.15 m),
//   so nearest-frontier, run by the same session (planner strategy), shows
//   whether the loops agree. The nbv pair is run and printed too
//   (TheNbvPlannerIsMeasured): its distances are figures, not asserted.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <chrono>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <sstream>
#include <vector>

#include <unistd.h>

#include "sim/explore_bench/bench_explore.hpp"
#include "tests/e2e/hil_rig.hpp"

namespace {

using namespace std::chrono_literals;
using nbvscout::e2e_test::HilRig;
namespace fs = std::filesystem;

const std::string kSrc = NBVSCOUT_SOURCE_DIR;
const std::string kMap = kSrc + "/sim/world/maps/office.yaml";
const nbvscout::core::Pose2 kStart{2.0, 7.0, 0.0};
constexpr std::size_t kPositions = 3;
constexpr double kTolerance_m = 0.2;
const std::string kQuiet = "laser:\n  range_sigma_m: 0.0\n  grazing_range_sigma_m: 0.0\n";

// The distance between the HIL's and the benchmark's first kPositions
// sensing positions with `strategy`, each printed; empty on a failure.
std::vector<double> distances(const std::string& strategy) {
  HilRig rig(kMap, kStart);
  EXPECT_TRUE(rig.ok());
  if (!rig.ok()) return {};
  rig.set_sim_overrides(kQuiet);
  rig.set_planner_strategy(strategy);
  std::string error;
  if (!rig.start_sim(error) || !rig.start_nbv(rig.nbv(), 0, error, {"--max-views", std::to_string(kPositions)}) ||
      !rig.start_onboard(rig.link_port(), error)) {
    ADD_FAILURE() << error;
    return {};
  }
  const std::optional<int> nbv_status = rig.wait_exit(rig.nbv(), 200s);
  if (nbv_status.value_or(-1) != 0) {
    rig.print_tails(std::cout);
    ADD_FAILURE() << "nbvscout-nbv did not finish";
    return {};
  }
  const nlohmann::json hil = rig.report();
  rig.stop_all();
  if (!hil.contains("sensing_positions") || hil["sensing_positions"].size() != kPositions) {
    ADD_FAILURE() << hil.dump();
    return {};
  }

  // The benchmark with nbvscout-nbv's planner section (planner.yaml, as the
  // rig writes it) and the simulator's world (sim.yaml is world.yaml plus
  // the emulators), noise-free alike.
  const std::string tag = std::to_string(::getpid());
  const fs::path planner = fs::temp_directory_path() / ("nbvscout-agreement-planner-" + tag + ".yaml");
  const fs::path world = fs::temp_directory_path() / ("nbvscout-agreement-world-" + tag + ".yaml");
  {
    std::ofstream f(planner);
    f << "file: " << kSrc << "/config/planner.yaml\n";
    std::ofstream w(world);
    w << "file: " << kSrc << "/config/world.yaml\n" << kQuiet;
  }
  nbvscout::explore_bench::BenchExploreOptions o;
  o.map = kMap;
  o.strategy = strategy;
  o.start = "2.0,7.0,0.0";
  o.world_config = world;
  o.layout_config = kSrc + "/config/layout.yaml";
  o.planner_config = planner;
  o.max_views = kPositions;
  std::ostringstream log;
  nbvscout::explore_bench::BenchExploreSummary bench;
  EXPECT_EQ(nbvscout::explore_bench::run_bench_explore(o, log, &bench), 0) << log.str();
  fs::remove(planner);
  fs::remove(world);
  if (bench.sensing_positions.size() != kPositions) {
    ADD_FAILURE() << log.str();
    return {};
  }
  std::vector<double> d;
  for (std::size_t i = 0; i < kPositions; ++i) {
    const nbvscout::core::Vec2 h{hil["sensing_positions"][i][0].get<double>(), hil["sensing_positions"][i][1].get<double>()};
    const nbvscout::core::Vec2 b = bench.sensing_positions[i];
    d.push_back(nbvscout::core::norm(h - b));
    std::printf("[ agreement ] %s view %zu: HIL (%.3f, %.3f), bench (%.3f, %.3f), %.3f m apart\n", strategy.c_str(),
                i + 1, h.x, h.y, b.x, b.y, d.back());
  }
  return d;
}

TEST(HilBenchAgreement, TheFirstThreeSensingPositionsAgreeWithin20cm) {
  const std::vector<double> d = distances("nearest-frontier");
  ASSERT_EQ(d.size(), kPositions);
  for (std::size_t i = 0; i < kPositions; ++i) EXPECT_LE(d[i], kTolerance_m) << "view " << i + 1;
}

TEST(HilBenchAgreement, TheNbvPlannerIsMeasured) {
  const std::vector<double> d = distances("nbv");
  ASSERT_EQ(d.size(), kPositions);
  // The first view is where the robot powered on, in both: the loop's own frame.
  EXPECT_LE(d[0], 0.05);
}

}  // namespace
