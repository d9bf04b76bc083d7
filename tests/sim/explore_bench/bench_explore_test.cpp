// nbvscout-bench-explore on the shipped office map (sim/world/maps/office.yaml):
// the production loop (ExplorationSession fed through the wire encoding and
// LinkModelAdapter by the simulated robot) must cover the reachable area
// without a collision, deterministically for a seed, with every strategy.
#include <gtest/gtest.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "sim/explore_bench/bench_explore.hpp"

namespace nbvscout::explore_bench {
namespace {

BenchExploreOptions office(const std::string& strategy) {
  BenchExploreOptions o;
  o.map = NBVSCOUT_SOURCE_DIR "/sim/world/maps/office.yaml";
  o.strategy = strategy;
  o.world_config = NBVSCOUT_SOURCE_DIR "/config/world.yaml";
  o.layout_config = NBVSCOUT_SOURCE_DIR "/config/layout.yaml";
  o.planner_config = NBVSCOUT_SOURCE_DIR "/config/planner.yaml";
  o.start = "2.0,7.0,0.0";
  o.seed = 7;
  return o;
}

TEST(BenchExplore, NbvCoversTheOfficeWithoutCollisions) {
  BenchExploreOptions o = office("nbv");
  o.out = std::filesystem::temp_directory_path() / "nbvscout_bench_explore_test.json";
  std::ostringstream log;
  BenchExploreSummary s;
  const auto t0 = std::chrono::steady_clock::now();
  EXPECT_EQ(run_bench_explore(o, log, &s), 0) << log.str();
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  // Speed is bench-explore's own figure (plan_ms_p95, bench/), not asserted here:
  // this test also runs under AddressSanitizer, 20 to 70 times slower.
  std::printf("[ bench-explore ] office, nbv: %zu views, %.1f m, coverage %.3f, stop %s, %.0f s simulated in %.1f s\n",
              s.views, s.path_m, s.coverage, s.stop.c_str(), s.simulated_s, seconds);
  EXPECT_GT(s.coverage, 0.95) << log.str();
  EXPECT_EQ(s.collisions, 0U) << log.str();
  EXPECT_NE(s.stop, "timeout") << log.str();
  // Paced in real time, simulated time could not run ahead of the wall
  // clock; unpaced it does by far (about 80x in release, 2.5x under ASan
  // since every scan streamed while driving is aligned).
  EXPECT_GT(s.simulated_s, 1.2 * seconds) << "no real-time pacing";
  ASSERT_EQ(s.curve.size(), s.views);
  for (std::size_t i = 1; i < s.curve.size(); ++i) EXPECT_GE(s.curve[i][1], s.curve[i - 1][1]);  // path grows
  std::ifstream in(o.out);
  const nlohmann::json r = nlohmann::json::parse(in);
  for (const char* key : {"map", "strategy", "views", "path_m", "coverage", "curve", "positions", "sensing_positions",
                          "plan_ms_p95", "collisions", "stop", "pose_error_max_m", "views_to_95", "path_m_to_95",
                          "start", "max_range_m", "incidence_rad", "closed_free_edges", "protective_stops"}) {
    EXPECT_TRUE(r.contains(key)) << key;
  }
  EXPECT_EQ(r["positions"].size(), s.views);
  EXPECT_EQ(r["sensing_positions"].size(), s.views);
  // The first view is taken where the robot powered on: F's origin.
  EXPECT_NEAR(r["sensing_positions"][0][0].get<double>(), 0.0, 0.05);
  EXPECT_NEAR(r["positions"][0][0].get<double>(), 2.0, 1e-9);
  EXPECT_EQ(r["strategy"], "nbv");
  std::filesystem::remove(o.out);
}

TEST(BenchExplore, DeterministicForASeed) {
  BenchExploreOptions o = office("nbv");
  o.max_views = 5;
  std::ostringstream log;
  BenchExploreSummary a;
  BenchExploreSummary b;
  ASSERT_EQ(run_bench_explore(o, log, &a), 0) << log.str();
  ASSERT_EQ(run_bench_explore(o, log, &b), 0) << log.str();
  EXPECT_EQ(a.curve, b.curve);
  EXPECT_EQ(a.positions.size(), b.positions.size());
}

TEST(BenchExplore, BaselinesRunInTheSameSession) {
  BenchExploreOptions n = office("nbv");
  n.max_views = 6;
  std::ostringstream nlog;
  BenchExploreSummary nbv;
  ASSERT_EQ(run_bench_explore(n, nlog, &nbv), 0) << nlog.str();
  for (const char* strategy : {"nearest-frontier", "explore-lite"}) {
    BenchExploreOptions o = office(strategy);
    o.max_views = 6;
    std::ostringstream log;
    BenchExploreSummary s;
    EXPECT_EQ(run_bench_explore(o, log, &s), 0) << strategy << ": " << log.str();
    EXPECT_EQ(s.collisions, 0U) << strategy << ": " << log.str();
    ASSERT_GE(s.curve.size(), 2U) << strategy;
    EXPECT_GT(s.coverage, s.curve.front()[2]) << strategy;  // moving saw more than the first view
    // The session planned with the baseline, not the NBV planner: from the
    // same first view it goes elsewhere.
    ASSERT_GE(nbv.sensing_positions.size(), 2U);
    EXPECT_GT(core::norm(s.sensing_positions[1] - nbv.sensing_positions[1]), 0.05) << strategy;
  }
}

TEST(BenchExplore, BadInputIsReported) {
  BenchExploreOptions o = office("nbv");
  o.start = "2.0;7.0";
  std::ostringstream log;
  EXPECT_EQ(run_bench_explore(o, log), 2);
  EXPECT_NE(log.str().find("--start"), std::string::npos);
  o.start = "-5.0,-5.0,0.0";  // outside the building
  std::ostringstream log2;
  EXPECT_EQ(run_bench_explore(o, log2), 1);
}

}  // namespace
}  // namespace nbvscout::explore_bench
