// `nbvscout-bench-explore`: one exploration run of a simulated floor plan
// through the production loop, in fast mode (no real-time pacing). The
// NBV process's own ExplorationSession (offboard/explorer) plans, drives
// and merges; the robot is SimulatedRobot (the onboard View360,
// PathFollower, VelocityLimiter, fitter and wire conversion on a
// DiffDriveRobot and a SimulatedLaser, collisions counted). Each model the
// robot sends goes through the wire and journal encoding and
// LinkModelAdapter, and each Status becomes a StatusEvent, exactly as
// nbvscout-nbv does (offboard/nbv_app); the session's commands go back to
// the robot; time advances by the robot's 20 ms control cycle, and the
// session gets on_tick every cycle. The run ends when the session does
// (its stop reason: complete, no-candidate, max-views, stuck), or after
// a simulated-time budget (600 s per allowed view: "timeout").
//
// The planner's strategy (--strategy, else planner.yaml's `strategy`)
// picks NbvPlanner or a frontier baseline inside the session. The
// sensor's r, R and eta are the laser's (config/world.yaml) and go to the
// robot's sensing model, the layout and the planner alike. --incidence-rad
// sets eta for all of them and the laser (how grazing a return the
// simulated laser gives back); --max-range-m sets R of the sensing model
// only: the laser keeps its physical range, as a real LMS does when the
// robot is configured for a shorter R, and the polylines it fits beyond R
// tell the base those beams are free up to R (LinkModelAdapter). Coverage is ReachableArea::
// fraction_inside(F) after each view. The JSON report: map, strategy,
// views, path_m (the session's odometry path), coverage, curve [[views,
// path_m, coverage], ...], positions (true x, y of each view, map frame),
// sensing_positions (the session's view positions in F, whose frame is
// the odometry frame at power-on, as nbvscout-nbv's report has them),
// plan_ms_p95 (wall time of the session's planning steps), collisions,
// protective_stops, models_streamed / models_tracked / models_gated
// (continuous-mode models received, those whose alignment moved the
// estimate while driving, and those the chi-square gate left out),
// views_to_95 / path_m_to_95 (first curve point with coverage >= 0.95,
// null if never), stop, pose_error_max_m (largest distance between a
// view's estimate and the truth), view_error_max_m (the same for every
// view of the final layout, after the pose graph's last optimisation),
// wall_deviation_max_m and wall_beyond_5cm_m (its solid edges against the
// floor plan's walls, WallDeviation),
// loop_closures, loops_gated (loop alignments that disagreed with the
// graph, left out), optimisations and optimise_ms_p95 / optimise_ms_max /
// optimise_nodes (the pose graph's, solve + re-merge), start, max_range_m
// (R), laser_max_range_m, incidence_rad, simulated_s, closed_free_edges (the session's, as
// nbvscout-nbv's report).
//
// Memory: the floor plan, the session (layout and planner indexes) and one
// record per view. Complexity: per control cycle O(1) plus the session's
// tick; per view stop one ray-cast scan, fit, adapter cast and layout
// step; per view one coverage clip and one plan.
#pragma once

#include <CLI/CLI.hpp>

#include <cstdint>
#include <filesystem>
#include <iosfwd>
#include <optional>
#include <string>
#include <array>
#include <vector>

#include "core/vec2.hpp"
#include "offboard/layout/safe_region.hpp"

namespace nbvscout::explore_bench {

struct BenchExploreOptions {
  std::filesystem::path map;
  std::string strategy;                  // nbv | nearest-frontier | explore-lite; empty: the planner config's
  std::string start;                     // "x,y,yaw" (m, m, rad); empty: the map's suggested start
  std::optional<std::uint64_t> seed;     // planner sampler and laser noise; default: the configs'
  std::filesystem::path out;             // report JSON (optional)
  std::filesystem::path svg;             // final layout drawing (optional)
  std::filesystem::path world_config;    // optional: built-in defaults = config/world.yaml
  std::filesystem::path layout_config;   // optional: built-in defaults = config/layout.yaml
  std::filesystem::path planner_config;  // optional: built-in defaults = config/planner.yaml
  std::optional<double> max_range_m;     // overrides R of the sensing model (robot, layout, planner), not the laser
  std::optional<double> incidence_rad;   // overrides eta of the laser, layout and planner
  std::optional<std::uint32_t> max_views;
  // The simulated robot's odometry error (SimulatedRobotParams); 0: exact.
  double odometry_scale_error = 0.0;
  double odometry_turn_error = 0.0;
  double odometry_drift_rad_per_m = 0.0;
  bool no_track = false;  // explorer.track_while_driving off (the robot does not stream while driving)
};

struct BenchExploreSummary {
  std::size_t views = 0;
  double path_m = 0.0;
  double coverage = 0.0;
  double plan_ms_p95 = 0.0;
  std::uint32_t collisions = 0;
  std::uint32_t protective_stops = 0;  // the simulated robot's onboard protective stop engaged
  std::uint64_t models_streamed = 0;   // continuous-mode models the session received
  std::uint64_t models_tracked = 0;    // ... whose alignment moved the estimate while driving
  std::uint64_t models_gated = 0;      // ... whose alignment the chi-square gate left out
  double pose_error_max_m = 0.0;  // largest distance between the layout's and the simulator's robot position
  double view_error_max_m = 0.0;  // largest distance between a final view pose and its true sensor position
  // Per final view: layout step, its pose minus the true sensor pose (x m, y m, theta rad).
  std::vector<std::array<double, 4>> view_errors;
  double wall_deviation_max_m = 0.0;  // the final layout's solid edges against the floor plan's walls (WallDeviation)
  double wall_beyond_5cm_m = 0.0;     // solid length farther than 5 cm from a true wall
  std::size_t loop_closures = 0;  // pose graph loop-closure edges
  std::size_t loops_gated = 0;    // loop alignments left out by the graph's gate
  std::uint32_t optimisations = 0;
  double optimise_ms_p95 = 0.0;   // solve + re-merge per optimisation (wall time)
  double optimise_ms_max = 0.0;
  std::size_t optimise_nodes = 0; // graph views at the last optimisation
  std::string stop;               // why the run ended
  std::vector<std::vector<double>> curve;
  std::vector<core::Vec2> positions;          // true view positions, map frame
  std::vector<core::Vec2> sensing_positions;  // the session's view positions, F's frame
  double simulated_s = 0.0;
  layout::SafeRegion region;       // F when the run ended (the planner's input)
  core::Vec2 position;             // the robot's last position estimate in F's frame
  std::vector<core::Vec2> visited; // sensing positions and given-up goals, in F's frame
};

void add_bench_explore_options(CLI::App& app, BenchExploreOptions& options);

// Runs it; the process exit code (0 done, 1 a collision or an input that
// cannot be used, 2 a bad option or config). Messages go to `log`.
[[nodiscard]] int run_bench_explore(const BenchExploreOptions& options, std::ostream& log,
                                    BenchExploreSummary* summary = nullptr);

}  // namespace nbvscout::explore_bench
