// nbvscout-eval: evaluation figures computed outside the production
// programs. `coverage` reads a layout the NBV process wrote (layout.json or
// a views/view-NNN.json snapshot) and prints the fraction of the floor
// plan's reachable free area inside its free region (GroundTruthCoverage),
// with the robot radius of the NBV process's configuration:
//   nbvscout-eval coverage --config offboard.yaml --map M --start x,y,yaw --layout L
//   -> "coverage 0.998062"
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

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"nbvscout-eval: evaluation figures of an exploration run"};
  app.require_subcommand(1);
  CLI::App* cov = app.add_subcommand("coverage", "the layout's coverage of the floor plan's reachable free area");
  std::filesystem::path config;
  std::filesystem::path map;
  std::filesystem::path layout_path;
  std::string start;
  cov->add_option("--config", config, "the NBV process's configuration (the planner's robot radius)")
      ->required()
      ->check(CLI::ExistingFile);
  cov->add_option("--map", map, "floor plan the robot explored")->required()->check(CLI::ExistingFile);
  cov->add_option("--start", start, "the robot's power-on pose in the floor plan: x,y,yaw (m, m, rad)")->required();
  cov->add_option("--layout", layout_path, "layout JSON written by nbvscout-nbv")->required()->check(CLI::ExistingFile);
  CLI11_PARSE(app, argc, argv);

  const std::optional<nbvscout::core::Pose2> pose = parse_pose(start);
  if (!pose) {
    std::cerr << "nbvscout-eval: --start must be x,y,yaw (got '" << start << "')\n";
    return 2;
  }
  std::string error;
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
  std::ifstream in(layout_path);
  nbvscout::layout::LayoutModel model;
  if (!nbvscout::layout::read_model_json(in, model, error)) {
    std::cerr << "nbvscout-eval: " << layout_path.string() << ": " << error << "\n";
    return 2;
  }
  std::printf("coverage %s\n", std::to_string(truth->of(model)).c_str());
  return 0;
}
