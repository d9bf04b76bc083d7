// `nbvscout bench-explore`: one exploration run in the world simulator, in
// fast mode (no real-time pacing). A disc robot (DiffDriveRobot, collisions
// checked and counted) carries the simulated LMS (SimulatedLaser); at every
// sensing position it takes a 360 deg view, four 180 deg scans 90 deg apart
// (turning in place); each scan goes through the onboard fitter, and the four
// become one local model of the view (LocalModelBuilder::build_view: no fov
// edge bounds it, so only what the view saw is merged), aligned and merged
// by the layout (LayoutBuilder) with the simulator's odometry as the prior.
// With --per-scan (or when the scans make no view) each scan is a local
// model aligned and merged in turn, as the first version did. Then the
// strategy plans the next position on F (NbvPlanner, or FrontierPlanner for
// nearest-frontier and explore-lite), the plan's waypoints are carried from
// F's frame into the odometry frame by the current alignment, and the robot
// turns and drives straight along them. The run ends when the strategy
// finds no goal (termination, or nothing reachable) or after max_views.
//
// The sensor's r, R and eta are the laser's (config/world.yaml): the layout's
// local models use its R (so free arcs never reach beyond what the laser
// could see), and --max-range-m / --incidence-rad set all three models at
// once. Coverage is ReachableArea::fraction_inside(F) after each view.
// The JSON report: map, strategy, views (360 deg views), path_m (odometer),
// coverage, curve [[views, path_m, coverage], ...], positions (true x, y of
// each view), plan_ms_p95, collisions, plus views_to_95 / path_m_to_95 (the
// first curve point with coverage >= 0.95, null if never), the stop reason
// and pose_error_max_m (the layout's worst position error at a view).
//
// Memory: the floor plan, the layout, the planner's indexes and one record
// per view. Complexity per view: four fits, local models, alignments and
// merges, one coverage clip and one plan.
#pragma once

#include <CLI/CLI.hpp>
#include <cstdint>
#include <filesystem>
#include <iosfwd>
#include <optional>
#include <string>
#include <vector>

#include "core/vec2.hpp"
#include "offboard/layout/safe_region.hpp"

namespace nbvscout::cli {

struct BenchExploreOptions {
  std::filesystem::path map;
  std::string strategy = "nbv";          // nbv | nearest-frontier | explore-lite
  std::string start;                     // "x,y,yaw" (m, m, rad); empty: the map's suggested start
  std::optional<std::uint64_t> seed;     // planner sampler and laser noise; default: the configs'
  std::filesystem::path out;             // report JSON (optional)
  std::filesystem::path svg;             // final layout drawing (optional)
  std::filesystem::path world_config;    // optional: built-in defaults = config/world.yaml
  std::filesystem::path layout_config;   // optional: built-in defaults = config/layout.yaml
  std::filesystem::path planner_config;  // optional: built-in defaults = config/planner.yaml
  std::optional<double> max_range_m;     // overrides R of the laser, layout and planner
  std::optional<double> incidence_rad;   // overrides eta of the laser, layout and planner
  std::optional<std::uint32_t> max_views;
  bool per_scan = false;                 // merge each scan of a view on its own
};

struct BenchExploreSummary {
  std::size_t views = 0;
  double path_m = 0.0;
  double coverage = 0.0;
  double plan_ms_p95 = 0.0;
  std::uint32_t collisions = 0;
  double pose_error_max_m = 0.0;  // largest distance between the layout's and the simulator's robot position
  std::string stop;  // why the run ended
  std::vector<std::vector<double>> curve;
  layout::SafeRegion region;           // F when the run ended (the planner's input)
  core::Vec2 position;               // the robot's last position estimate in F's frame
  std::vector<core::Vec2> visited;   // sensing positions and unreachable goals, in F's frame
};

CLI::App* add_bench_explore_command(CLI::App& app, BenchExploreOptions& options);

// Runs it; the process exit code (1 when a collision happened). Messages go to `log`.
[[nodiscard]] int run_bench_explore(const BenchExploreOptions& options, std::ostream& log,
                                    BenchExploreSummary* summary = nullptr);

}  // namespace nbvscout::cli
