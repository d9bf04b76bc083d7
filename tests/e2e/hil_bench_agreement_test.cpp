// Issue 16, item 1: the benchmark runs the production loop. The same
// floor plan (the shipped office), start and seeds are explored twice:
// once hardware in the loop (nbvscout-sim, nbvscout-onboard and
// nbvscout-nbv as real processes, in real time) and once by
// nbvscout-bench-explore's simulated robot in fast simulated time, both
// with nbvscout-nbv's planner settings (offboard.yaml's clearance 0.2 m).
// Both choose their sensing positions with the same ExplorationSession on
// layouts built from the same onboard fitter's polylines, so the first
// three sensing positions (the power-on pose and the first two planned
// views, in F's frame, the odometry frame at power-on) must agree within
// 0.2 m. nbvscout-nbv writes its positions into report.json
// (sensing_positions).
// Both lasers are noise-free (range_sigma_m 0): the HIL's LMS emulator
// draws its noise for every scan it streams (37.5 scans/s, at wall-clock
// moments), the benchmark only for the scans it uses, so no seed gives the
// two the same draws; and the planner's choice moves with the noise itself
// (the benchmark alone, laser seeds 1 to 5: its second view spreads over
// 0.7 m, its third over 2 m). Noise-free, what is left to differ is the
// loop: the view stops' timing and headings, the odometry, the link.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <chrono>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <sstream>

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

TEST(HilBenchAgreement, TheFirstThreeSensingPositionsAgreeWithin20cm) {
  const std::string quiet = "laser:\n  range_sigma_m: 0.0\n  grazing_range_sigma_m: 0.0\n";
  HilRig rig(kMap, kStart);
  ASSERT_TRUE(rig.ok());
  rig.set_sim_overrides(quiet);
  std::string error;
  ASSERT_TRUE(rig.start_sim(error)) << error;
  ASSERT_TRUE(rig.start_nbv(rig.nbv(), 0, error, {"--max-views", std::to_string(kPositions)})) << error;
  ASSERT_TRUE(rig.start_onboard(rig.link_port(), error)) << error;
  const std::optional<int> nbv_status = rig.wait_exit(rig.nbv(), 200s);
  if (nbv_status.value_or(-1) != 0) rig.print_tails(std::cout);
  ASSERT_EQ(nbv_status.value_or(-1), 0);
  const nlohmann::json hil = rig.report();
  rig.stop_all();
  ASSERT_TRUE(hil.contains("sensing_positions")) << hil.dump();
  ASSERT_EQ(hil["sensing_positions"].size(), kPositions) << hil.dump();

  // The benchmark with nbvscout-nbv's planner section (planner.yaml with
  // offboard.yaml's override, as the rig writes it) and the simulator's
  // world (sim.yaml is world.yaml plus the emulators), noise-free alike.
  const std::string tag = std::to_string(::getpid());
  const fs::path planner = fs::temp_directory_path() / ("nbvscout-agreement-planner-" + tag + ".yaml");
  const fs::path world = fs::temp_directory_path() / ("nbvscout-agreement-world-" + tag + ".yaml");
  {
    std::ofstream f(planner);
    f << "file: " << kSrc << "/config/planner.yaml\npath:\n  clearance_m: 0.2\n";
    std::ofstream w(world);
    w << "file: " << kSrc << "/config/world.yaml\n" << quiet;
  }
  nbvscout::explore_bench::BenchExploreOptions o;
  o.map = kMap;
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
  ASSERT_EQ(bench.sensing_positions.size(), kPositions) << log.str();

  for (std::size_t i = 0; i < kPositions; ++i) {
    const nbvscout::core::Vec2 h{hil["sensing_positions"][i][0].get<double>(), hil["sensing_positions"][i][1].get<double>()};
    const nbvscout::core::Vec2 b = bench.sensing_positions[i];
    const double d = nbvscout::core::norm(h - b);
    std::printf("[ agreement ] view %zu: HIL (%.3f, %.3f), bench (%.3f, %.3f), %.3f m apart\n", i + 1, h.x, h.y, b.x,
                b.y, d);
    EXPECT_LE(d, kTolerance_m) << "view " << i + 1;
  }
}

}  // namespace
