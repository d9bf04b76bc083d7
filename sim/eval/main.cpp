// nbvscout-eval: evaluation figures computed outside the production
// programs. `coverage` reads a layout the NBV process wrote (layout.json or
// a views/view-NNN.json snapshot) and prints the fraction of the floor
// plan's reachable free area inside its free region (GroundTruthCoverage),
// with the robot radius of the NBV process's configuration:
//   nbvscout-eval coverage --config offboard.yaml --map M --start x,y,yaw --layout L
//   -> "coverage 0.998062"
// `walls` measures how far the layout's solid edges lie from the plan's
// walls (explore_bench::WallDeviation, sampled every 2 cm):
//   nbvscout-eval walls --map M --start x,y,yaw --layout L [--tolerance-m 0.05]
//   -> "wall_deviation_max_m 0.0412 beyond_tolerance_m 0 solid_m 81.2"
#include <CLI/CLI.hpp>

#include <array>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>

#include "offboard/layout/model_json.hpp"
#include "offboard/nbv_app/offboard_config.hpp"
#include "sim/eval/ground_truth_coverage.hpp"
#include "sim/explore_bench/wall_deviation.hpp"
#include "sim/world/floor_plan.hpp"
#include "sim/world/world_config.hpp"

namespace {

std::optional<nbvscout::core::Pose2> parse_pose(const std::string& text) {
  std::array<double, 3> v{};
  std::istringstream in(text);
  for (std::size_t i = 0; i < 3; ++i) {
    if (!(in >> v[i])) return std::nullopt;
    if (i < 2 && in.get() != ',') return std::nullopt;
  }
  if (in.peek() != std::char_traits<char>::eof()) return std::nullopt;
  return nbvscout::core::Pose2{v[0], v[1], v[2]};
}

bool read_layout(const std::filesystem::path& path, nbvscout::layout::LayoutModel& model) {
  std::ifstream in(path);
  std::string error;
  if (!nbvscout::layout::read_model_json(in, model, error)) {
    std::cerr << "nbvscout-eval: " << path.string() << ": " << error << "\n";
    return false;
  }
  return true;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"nbvscout-eval: evaluation figures of an exploration run"};
  app.require_subcommand(1);
  std::filesystem::path config;
  std::filesystem::path map;
  std::filesystem::path layout_path;
  std::string start;
  double tolerance_m = 0.05;
  CLI::App* cov = app.add_subcommand("coverage", "the layout's coverage of the floor plan's reachable free area");
  cov->add_option("--config", config, "the NBV process's configuration (the planner's robot radius)")
      ->required()
      ->check(CLI::ExistingFile);
  CLI::App* walls = app.add_subcommand("walls", "how far the layout's solid edges lie from the floor plan's walls");
  walls->add_option("--tolerance-m", tolerance_m, "solid length farther than this is reported (m)")
      ->check(CLI::Range(0.0, 10.0));
  for (CLI::App* sub : {cov, walls}) {
    sub->add_option("--map", map, "floor plan the robot explored")->required()->check(CLI::ExistingFile);
    sub->add_option("--start", start, "the robot's power-on pose in the floor plan: x,y,yaw (m, m, rad)")->required();
    sub->add_option("--layout", layout_path, "layout JSON written by nbvscout-nbv")->required()->check(CLI::ExistingFile);
  }
  CLI11_PARSE(app, argc, argv);

  const std::optional<nbvscout::core::Pose2> pose = parse_pose(start);
  if (!pose) {
    std::cerr << "nbvscout-eval: --start must be x,y,yaw (got '" << start << "')\n";
    return 2;
  }
  std::string error;
  nbvscout::layout::LayoutModel model;
  if (walls->parsed()) {
    const nbvscout::world::WorldConfig wc;
    const std::optional<nbvscout::world::FloorPlan> plan = nbvscout::world::FloorPlan::load(map, wc.map, error);
    if (!plan) {
      std::cerr << "nbvscout-eval: " << error << "\n";
      return 2;
    }
    if (!read_layout(layout_path, model)) return 2;
    const nbvscout::explore_bench::WallDeviation deviation(*plan, *pose, 0.02);
    const nbvscout::explore_bench::WallDeviationResult r = deviation.measure(model, tolerance_m);
    std::printf("wall_deviation_max_m %.4f beyond_tolerance_m %.2f solid_m %.1f\n", r.max_m, r.beyond_m, r.solid_length_m);
    return 0;
  }
  const std::optional<nbvscout::nbv_app::OffboardConfig> c = nbvscout::nbv_app::load_offboard_config(config, error);
  if (!c) {
    std::cerr << "nbvscout-eval: " << error << "\n";
    return 2;
  }
  const std::optional<nbvscout::eval::GroundTruthCoverage> truth =
      nbvscout::eval::GroundTruthCoverage::load(map, *pose, c->planner.path.robot_radius_m, error);
  if (!truth) {
    std::cerr << "nbvscout-eval: " << error << "\n";
    return 2;
  }
  if (!read_layout(layout_path, model)) return 2;
  std::printf("coverage %s\n", std::to_string(truth->of(model)).c_str());
  return 0;
}
