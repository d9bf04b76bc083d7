#include <gtest/gtest.h>

#include <sstream>
#include <string>

#include "offboard/nbv/planner_config.hpp"

namespace nbvscout::nbv {
namespace {

TEST(PlannerConfig, ShippedFileEqualsTheDefaults) {
  std::string error;
  const std::optional<PlannerParams> p = load_planner_config(NBVSCOUT_SOURCE_DIR "/config/planner.yaml", error);
  ASSERT_TRUE(p.has_value()) << error;
  const PlannerParams d;
  EXPECT_EQ(p->strategy, d.strategy);
  EXPECT_EQ(p->strategy, Strategy::kNbv);
  EXPECT_EQ(p->sensing.max_range_m, d.sensing.max_range_m);
  EXPECT_EQ(p->sensing.max_incidence_rad, d.sensing.max_incidence_rad);
  EXPECT_EQ(p->candidates.samples, d.candidates.samples);
  EXPECT_EQ(p->candidates.seed, d.candidates.seed);
  EXPECT_EQ(p->candidates.rays, d.candidates.rays);
  EXPECT_EQ(p->candidates.min_overlap_m, d.candidates.min_overlap_m);
  EXPECT_EQ(p->candidates.overlap_range_m, d.candidates.overlap_range_m);
  EXPECT_EQ(p->candidates.wall_gap_m, d.candidates.wall_gap_m);
  EXPECT_EQ(p->candidates.refine_rays, d.candidates.refine_rays);
  EXPECT_EQ(p->candidates.refine_top, d.candidates.refine_top);
  EXPECT_EQ(p->candidates.min_gain_m, d.candidates.min_gain_m);
  EXPECT_EQ(p->candidates.min_gain_m2, d.candidates.min_gain_m2);
  EXPECT_EQ(p->candidates.lambda_per_m, d.candidates.lambda_per_m);
  EXPECT_EQ(p->candidates.revisit_radius_m, d.candidates.revisit_radius_m);
  EXPECT_EQ(p->path.robot_radius_m, d.path.robot_radius_m);
  EXPECT_EQ(p->path.clearance_m, d.path.clearance_m);
  EXPECT_EQ(p->path.simplify_m, d.path.simplify_m);
  EXPECT_EQ(p->max_free_edge_m, d.max_free_edge_m);
  EXPECT_EQ(p->frontier.potential_scale, d.frontier.potential_scale);
  EXPECT_EQ(p->frontier.gain_scale, d.frontier.gain_scale);
  EXPECT_EQ(p->frontier.blacklist_radius_m, d.frontier.blacklist_radius_m);
  EXPECT_EQ(p->exploration.max_views, d.exploration.max_views);
  EXPECT_EQ(p->exploration.beams, d.exploration.beams);
}

TEST(PlannerConfig, ErrorsNameTheKey) {
  std::string error;
  EXPECT_FALSE(parse_planner_config("candidates: {sampels: 3}\n", error).has_value());
  EXPECT_EQ(error, "candidates.sampels: unknown key");  // the one format, section.key: what is wrong
  EXPECT_FALSE(parse_planner_config("path: {robot_radius_m: fat}\n", error).has_value());
  EXPECT_EQ(error, "path.robot_radius_m: expected a number, got 'fat'");
  EXPECT_FALSE(parse_planner_config("paths: {a: 1}\n", error).has_value());
  EXPECT_EQ(error, "paths: unknown section");
  EXPECT_FALSE(parse_planner_config("candidates: {rays: -1}\n", error).has_value());
  EXPECT_EQ(error, "candidates.rays: must be in [0, 4294967295], got -1");
  EXPECT_FALSE(parse_planner_config("sensing: {max_range_m: 0}\n", error).has_value());
  const std::optional<PlannerParams> ok = parse_planner_config("candidates: {lambda_per_m: 0.5}\n", error);
  ASSERT_TRUE(ok.has_value()) << error;
  EXPECT_EQ(ok->candidates.lambda_per_m, 0.5);
}

TEST(PlannerConfig, TheStrategyIsOneOfThePlanners) {
  std::string error;
  const std::optional<PlannerParams> f = parse_planner_config("strategy: nearest-frontier\n", error);
  ASSERT_TRUE(f.has_value()) << error;
  EXPECT_EQ(f->strategy, Strategy::kNearestFrontier);
  const std::optional<PlannerParams> e = parse_planner_config("strategy: explore-lite\n", error);
  ASSERT_TRUE(e.has_value()) << error;
  EXPECT_EQ(e->strategy, Strategy::kExploreLite);
  EXPECT_FALSE(parse_planner_config("strategy: greedy\n", error).has_value());
  EXPECT_NE(error.find("strategy: must be one of"), std::string::npos) << error;
  EXPECT_NE(error.find("nearest-frontier"), std::string::npos) << error;
  PlannerParams bad;
  bad.strategy = static_cast<Strategy>(7);
  EXPECT_EQ(validate(bad), "strategy must be nbv, nearest-frontier or explore-lite");
  std::ostringstream printed;
  print_planner_config(printed, PlannerParams{}, "planner", {});
  EXPECT_NE(printed.str().find("planner.strategy = nbv"), std::string::npos) << printed.str();
}

}  // namespace
}  // namespace nbvscout::nbv
