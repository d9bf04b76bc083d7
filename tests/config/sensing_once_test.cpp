// The sensing model (r, R, eta, field of view) and the robot geometry are
// declared once in config/ (sensing.yaml, robot_geometry.yaml), and every
// program's loaded configuration has those values: a run cannot mix etas.
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>

#include "offboard/layout/layout_config.hpp"
#include "offboard/nbv/planner_config.hpp"
#include "offboard/nbv_app/offboard_config.hpp"
#include "onboard/app/robot_config.hpp"
#include "sim/hil/sim_config.hpp"
#include "sim/world/world_config.hpp"

namespace nbvscout {
namespace {

namespace fs = std::filesystem;

const fs::path kConfig = fs::path(NBVSCOUT_SOURCE_DIR) / "config";

std::string text(const fs::path& p) {
  std::ifstream in(p);
  std::ostringstream o;
  o << in.rdbuf();
  return o.str();
}

// The config files (comments dropped) that write `pattern` as a key.
std::vector<std::string> files_writing(const std::string& pattern) {
  std::vector<std::string> found;
  const std::regex key("^[^#\\n]*\\b(" + pattern + ")\\s*:", std::regex::multiline);
  for (const auto& e : fs::directory_iterator(kConfig)) {
    if (e.path().extension() != ".yaml") continue;
    const std::string t = text(e.path());
    for (auto it = std::sregex_iterator(t.begin(), t.end(), key); it != std::sregex_iterator(); ++it) {
      found.push_back(e.path().filename().string());
    }
  }
  std::sort(found.begin(), found.end());
  return found;
}

TEST(ConfigFiles, EtaRAndTheRobotGeometryAreWrittenOnce) {
  using V = std::vector<std::string>;
  EXPECT_EQ(files_writing("max_incidence_rad|incidence_limit_rad"), V{"sensing.yaml"});
  EXPECT_EQ(files_writing("max_range_m"), V{"sensing.yaml"});
  EXPECT_EQ(files_writing("min_range_m"), V{"sensing.yaml"});
  EXPECT_EQ(files_writing("fov_rad|field_of_view_rad"), V{"sensing.yaml"});
  EXPECT_EQ(files_writing("radius_m|robot_radius_m"), (V{"layout.yaml", "planner.yaml", "robot_geometry.yaml"}) )
      << "layout.yaml and planner.yaml only name robot_geometry.yaml#radius_m";
  EXPECT_EQ(files_writing("yaw_rad"), V{"robot_geometry.yaml"});
}

TEST(ConfigFiles, EveryProgramLoadsTheOneSensingModel) {
  std::string error;
  const YAML::Node sensing = YAML::LoadFile((kConfig / "sensing.yaml").string());
  const double eta = sensing["max_incidence_rad"].as<double>();
  const double big_r = sensing["max_range_m"].as<double>();
  const double small_r = sensing["min_range_m"].as<double>();
  const double fov = sensing["fov_rad"].as<double>();
  const double radius = YAML::LoadFile((kConfig / "robot_geometry.yaml").string())["radius_m"].as<double>();

  for (const char* name : {"robot.yaml", "robot-emulators.yaml"}) {
    const auto robot = app::load_robot_config(kConfig / name, error);
    ASSERT_TRUE(robot) << error;
    EXPECT_EQ(robot->sensing.max_incidence_rad, eta) << name;
    EXPECT_EQ(robot->sensing.max_range_m, big_r) << name;
    EXPECT_EQ(robot->sensing.min_range_m, small_r) << name;
  }
  const auto offboard = nbv_app::load_offboard_config(kConfig / "offboard.yaml", error);
  ASSERT_TRUE(offboard) << error;
  const auto layout = layout::load_layout_config(kConfig / "layout.yaml", error);
  ASSERT_TRUE(layout) << error;
  for (const layout::LayoutConfig* l : {&offboard->layout, &*layout}) {
    EXPECT_EQ(l->layout.sensing.max_incidence_rad, eta);
    EXPECT_EQ(l->layout.sensing.max_range_m, big_r);
    EXPECT_EQ(l->layout.sensing.min_range_m, small_r);
    EXPECT_EQ(l->layout.sensing.fov_rad, fov);
    EXPECT_EQ(l->layout.robot_radius_m, radius);
  }
  const auto planner = nbv::load_planner_config(kConfig / "planner.yaml", error);
  ASSERT_TRUE(planner) << error;
  for (const nbv::PlannerParams* p : {&offboard->planner, &*planner}) {
    EXPECT_EQ(p->sensing.max_incidence_rad, eta);
    EXPECT_EQ(p->sensing.max_range_m, big_r);
    EXPECT_EQ(p->sensing.min_range_m, small_r);
    EXPECT_EQ(p->path.robot_radius_m, radius);
  }
  const auto world = world::load_world_config(kConfig / "world.yaml", error);
  ASSERT_TRUE(world) << error;
  const auto sim = hil::load_sim_config(kConfig / "sim.yaml", error);
  ASSERT_TRUE(sim) << error;
  for (const world::WorldConfig* w : {&*world, &sim->world}) {
    EXPECT_EQ(w->laser.incidence_limit_rad, eta);
    EXPECT_EQ(w->laser.max_range_m, big_r);
    EXPECT_EQ(w->laser.min_range_m, small_r);
    EXPECT_EQ(w->laser.field_of_view_rad, fov);
    EXPECT_EQ(w->robot_radius_m, radius);
  }
}

// The built-in defaults (used when a program or bench is given no file)
// are sensing.yaml's too, but for the layout's R (12 m: the CARMEN logs'
// LMS cm mode, what `nbvscout layout` reads without --config).
TEST(ConfigFiles, TheBuiltInDefaultsAreTheDeclaredOnes) {
  const YAML::Node sensing = YAML::LoadFile((kConfig / "sensing.yaml").string());
  const double eta = sensing["max_incidence_rad"].as<double>();
  EXPECT_EQ(app::SensingModel{}.max_incidence_rad, eta);
  EXPECT_EQ(nbv::PlannerParams{}.sensing.max_incidence_rad, eta);
  EXPECT_EQ(layout::LayoutConfig{}.layout.sensing.max_incidence_rad, eta);
  EXPECT_NEAR(world::LaserParams{}.incidence_limit_rad, eta, 1e-15);
  EXPECT_EQ(nbv::PlannerParams{}.sensing.max_range_m, sensing["max_range_m"].as<double>());
  EXPECT_EQ(world::LaserParams{}.max_range_m, sensing["max_range_m"].as<double>());
}

}  // namespace
}  // namespace nbvscout
