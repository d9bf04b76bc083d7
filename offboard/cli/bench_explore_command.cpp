#include "offboard/cli/bench_explore_command.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <fstream>
#include <memory>
#include <numbers>
#include <ostream>
#include <span>
#include <sstream>
#include <utility>

#include "offboard/cli/same_file_guard.hpp"
#include "offboard/layout/layout_builder.hpp"
#include "offboard/layout/layout_config.hpp"
#include "offboard/layout/local_model_builder.hpp"
#include "offboard/layout/millimetres.hpp"
#include "offboard/layout/model_svg.hpp"
#include "offboard/layout/relative_pose_error.hpp"
#include "offboard/nbv/frontier_planner.hpp"
#include "offboard/nbv/nbv_planner.hpp"
#include "offboard/nbv/planner_config.hpp"
#include "onboard/fit/scan_fitter.hpp"
#include "sim/world/diff_drive_robot.hpp"
#include "sim/world/floor_plan.hpp"
#include "sim/world/reachable_area.hpp"
#include "sim/world/simulated_laser.hpp"
#include "sim/world/world_config.hpp"

namespace nbvscout::cli {

namespace {

core::Pose2 to_layout(const core::Pose2& p) { return {p.x, p.y, p.theta}; }

std::optional<core::Pose2> parse_start(const std::string& text) {
  std::array<double, 3> v{};
  std::istringstream in(text);
  for (std::size_t i = 0; i < 3; ++i) {
    if (!(in >> v[i])) return std::nullopt;
    if (i < 2 && in.get() != ',') return std::nullopt;
  }
  if (!in.eof() && in.peek() != std::char_traits<char>::eof()) return std::nullopt;
  return core::Pose2{v[0], v[1], v[2]};
}

std::vector<world::Ring> region_rings(const layout::SafeRegion& region) {
  std::vector<world::Ring> out;
  for (const layout::LabelledRing& ring : region.rings) {
    world::Ring r;
    for (const ClipperLib::IntPoint& p : ring.path) r.push_back({layout::to_m(p.X), layout::to_m(p.Y)});
    out.push_back(std::move(r));
  }
  return out;
}

// Turns in place to face `target`, then drives straight to it. False on a collision.
bool drive_to(world::DiffDriveRobot& robot, core::Vec2 target, const nbv::ExplorationParams& e) {
  const core::Pose2 p = robot.pose();
  const core::Vec2 d = target - core::Vec2{p.x, p.y};
  const double dist = core::norm(d);
  if (dist < 1e-6) return true;
  const double turn = core::wrap_angle(std::atan2(d.y, d.x) - p.theta);
  if (std::abs(turn) > 1e-9) {
    static_cast<void>(robot.step(0.0, std::copysign(e.angular_speed_radps, turn), std::abs(turn) / e.angular_speed_radps));
  }
  double left = dist;
  const double chunk = 5.0 * e.linear_speed_mps;  // 5 s per step
  while (left > 1e-9) {
    const double s = std::min(left, chunk);
    if (robot.step(e.linear_speed_mps, 0.0, s / e.linear_speed_mps) != world::MoveStatus::kMoved) return false;
    left -= s;
  }
  return true;
}

}  // namespace

CLI::App* add_bench_explore_command(CLI::App& app, BenchExploreOptions& o) {
  CLI::App* cmd = app.add_subcommand(
      "bench-explore",
      "explore a simulated floor plan with the NBV planner or a frontier baseline, fitting and merging\n"
      "every scan as the robot does, and report views, path length, coverage and planning time");
  cmd->add_option("--map", o.map, "floor plan: ROS map_server YAML or HouseExpo JSON")->required()->check(CLI::ExistingFile);
  cmd->add_option("--strategy", o.strategy, "nbv, nearest-frontier or explore-lite")
      ->check(CLI::IsMember({"nbv", "nearest-frontier", "explore-lite"}));
  cmd->add_option("--start", o.start, "start pose x,y,yaw (m, m, rad); default: the map's suggested start");
  cmd->add_option("--seed", o.seed, "seed of the planner's sampler and the laser noise");
  cmd->add_option("--out", o.out, "report JSON");
  cmd->add_option("--svg", o.svg, "drawing of the final layout");
  cmd->add_option("--world-config", o.world_config, "world YAML (default: built-in = config/world.yaml)")
      ->check(CLI::ExistingFile);
  cmd->add_option("--layout-config", o.layout_config, "layout YAML (default: built-in = config/layout.yaml)")
      ->check(CLI::ExistingFile);
  cmd->add_option("--planner-config", o.planner_config, "planner YAML (default: built-in = config/planner.yaml)")
      ->check(CLI::ExistingFile);
  cmd->add_option("--max-range-m", o.max_range_m, "R for the laser, the layout and the planner (m)");
  cmd->add_option("--incidence-rad", o.incidence_rad, "eta for the laser, the layout and the planner (rad)");
  cmd->add_option("--max-views", o.max_views, "stop after this many 360 deg views");
  cmd->add_flag("--per-scan", o.per_scan, "a local model per scan, not one per 360 deg view");
  return cmd;
}

int run_bench_explore(const BenchExploreOptions& o, std::ostream& log, BenchExploreSummary* summary) {
  if (const std::string e = output_overwrites_input({{"--map", o.map},
                                                     {"--world-config", o.world_config},
                                                     {"--layout-config", o.layout_config},
                                                     {"--planner-config", o.planner_config}},
                                                    {{"--out", o.out}, {"--svg", o.svg}});
      !e.empty()) {
    log << "nbvscout bench-explore: " << e << "\n";
    return 2;
  }
  std::string error;
  world::WorldConfig wc;
  if (!o.world_config.empty()) {
    const std::optional<world::WorldConfig> c = world::load_world_config(o.world_config, error);
    if (!c) {
      log << "nbvscout bench-explore: " << error << "\n";
      return 2;
    }
    wc = *c;
  }
  layout::LayoutConfig lc;
  if (!o.layout_config.empty()) {
    const std::optional<layout::LayoutConfig> c = layout::load_layout_config(o.layout_config, error);
    if (!c) {
      log << "nbvscout bench-explore: " << error << "\n";
      return 2;
    }
    lc = *c;
  }
  nbv::PlannerParams pp;
  if (!o.planner_config.empty()) {
    const std::optional<nbv::PlannerParams> c = nbv::load_planner_config(o.planner_config, error);
    if (!c) {
      log << "nbvscout bench-explore: " << error << "\n";
      return 2;
    }
    pp = *c;
  }
  if (o.max_range_m) {
    wc.laser.max_range_m = *o.max_range_m;
    pp.sensing.max_range_m = *o.max_range_m;
  }
  if (o.incidence_rad) {
    wc.laser.incidence_limit_rad = *o.incidence_rad;
    lc.layout.sensing.max_incidence_rad = *o.incidence_rad;
    pp.sensing.max_incidence_rad = *o.incidence_rad;
  }
  if (o.seed) {
    wc.laser.seed = *o.seed;
    pp.candidates.seed = *o.seed;
  }
  if (o.max_views) pp.exploration.max_views = *o.max_views;
  lc.layout.sensing.fov_rad = wc.laser.field_of_view_rad;
  lc.layout.sensing.min_range_m = wc.laser.min_range_m;
  lc.layout.sensing.max_range_m = wc.laser.max_range_m;
  pp.sensing.min_range_m = wc.laser.min_range_m;
  pp.path.robot_radius_m = wc.robot_radius_m;
  if (const world::LaserParamError e = world::validate(wc.laser); e != world::LaserParamError::kOk) {
    log << "nbvscout bench-explore: " << world::describe(e) << "\n";
    return 2;
  }
  if (const std::string_view e = layout::validate(lc.layout); !e.empty()) {
    log << "nbvscout bench-explore: " << e << "\n";
    return 2;
  }
  if (const std::string_view e = nbv::validate(pp); !e.empty()) {
    log << "nbvscout bench-explore: " << e << "\n";
    return 2;
  }

  std::optional<world::FloorPlan> plan = world::FloorPlan::load(o.map, wc.map, error);
  if (!plan) {
    log << "nbvscout bench-explore: " << error << "\n";
    return 1;
  }
  core::Pose2 start;
  if (!o.start.empty()) {
    const std::optional<core::Pose2> s = parse_start(o.start);
    if (!s) {
      log << "nbvscout bench-explore: --start must be x,y,yaw (got '" << o.start << "')\n";
      return 2;
    }
    start = *s;
  } else {
    const std::optional<core::Vec2> s = world::suggest_start(*plan, wc.robot_radius_m, 0.5 * wc.laser.max_range_m);
    if (!s) {
      log << "nbvscout bench-explore: the robot fits nowhere in " << o.map.string() << "\n";
      return 1;
    }
    start = {s->x, s->y, 0.0};
  }
  const std::optional<world::ReachableArea> truth =
      world::ReachableArea::compute(*plan, {start.x, start.y}, wc.robot_radius_m, error);
  if (!truth) {
    log << "nbvscout bench-explore: " << error << "\n";
    return 1;
  }
  world::DiffDriveRobot robot(*plan, wc.robot_radius_m);
  if (robot.place(start) != world::PlaceStatus::kOk) {
    log << "nbvscout bench-explore: the robot does not fit at the start " << start.x << "," << start.y << "\n";
    return 1;
  }
  world::SimulatedLaser laser(plan->index(), wc.laser);
  auto fitter = std::make_unique<fit::ScanFitter>(lc.fit);
  // The four scans of a 360 deg view and their fits, built into one local model.
  std::array<std::unique_ptr<core::Scan>, 4> view_scans;
  std::array<std::unique_ptr<fit::FitResult>, 4> view_fits;
  std::array<const core::Scan*, 4> scan_ptrs{};
  std::array<const fit::FitResult*, 4> fit_ptrs{};
  for (std::size_t k = 0; k < 4; ++k) {
    view_scans[k] = std::make_unique<core::Scan>();
    view_fits[k] = std::make_unique<fit::FitResult>();
    scan_ptrs[k] = view_scans[k].get();
    fit_ptrs[k] = view_fits[k].get();
  }
  std::array<core::Pose2, 4> view_odometry;
  std::array<core::Pose2, 4> in_view;
  layout::LocalModelBuilder local_builder(lc.layout.sensing, lc.layout.local);
  layout::LayoutBuilder builder(lc.layout);
  layout::LocalModel local;
  nbv::NbvPlanner nbv_planner(pp);
  const nbv::FrontierStrategy fs =
      o.strategy == "explore-lite" ? nbv::FrontierStrategy::kExploreLite : nbv::FrontierStrategy::kNearest;
  nbv::FrontierPlanner frontier_planner(pp, fs);

  const std::uint16_t beams = pp.exploration.beams;
  for (const std::unique_ptr<core::Scan>& scan : view_scans) {
    scan->count = beams;
    scan->angle_min = static_cast<float>(-0.5 * wc.laser.field_of_view_rad);
    scan->angle_increment = static_cast<float>(wc.laser.field_of_view_rad / static_cast<double>(beams - 1));
  }

  BenchExploreSummary s;
  nlohmann::json positions = nlohmann::json::array();
  std::vector<core::Vec2> visited;  // sensing positions in F's frame
  std::vector<double> plan_s;
  core::Pose2 estimate;   // last sensor pose estimate (F's frame)
  core::Pose2 odometry;   // the same pose by odometry
  double stamp = 0.0;
  std::vector<layout::ModelSegment> walls;
  s.stop = "max-views";
  for (;;) {
    for (std::size_t k = 0; k < 4; ++k) {
      if (k > 0) {
        const double quarter = 0.5 * std::numbers::pi;
        static_cast<void>(robot.step(0.0, pp.exploration.angular_speed_radps, quarter / pp.exploration.angular_speed_radps));
      }
      const core::Pose2 sensor = world::compose(robot.pose(), wc.sensor_mount);
      core::Scan& scan = *view_scans[k];
      laser.cast_regular(sensor, scan.angle_min, scan.angle_increment, std::span<float>(scan.range.data(), beams));
      scan.stamp_s = stamp;
      stamp += 1.0;
      fitter->fit(scan, *view_fits[k]);
      view_odometry[k] = to_layout(sensor);
      in_view[k] = view_odometry[0].between(view_odometry[k]);
    }
    // One local model for the whole view; scan by scan if the scans do not
    // make one (a laser mounted off the turning axis, r > 0).
    if (!o.per_scan && local_builder.build_view(scan_ptrs, fit_ptrs, in_view, local)) {
      odometry = view_odometry[0];
      estimate = builder.add(local, odometry).alignment.pose;
    } else {
      for (std::size_t k = 0; k < 4; ++k) {
        local_builder.build(*view_scans[k], *view_fits[k], local);
        odometry = view_odometry[k];
        estimate = builder.add(local, odometry).alignment.pose;
      }
    }
    ++s.views;
    // The robot's centre in F's frame: the sensor estimate composed with the mount's inverse.
    const core::Pose2 robot_estimate = estimate.compose(to_layout(wc.sensor_mount).inverse());
    visited.push_back(robot_estimate.translation());
    positions.push_back({robot.pose().x, robot.pose().y});
    s.pose_error_max_m = std::max(s.pose_error_max_m, std::hypot(robot_estimate.x - robot.pose().x,
                                                                  robot_estimate.y - robot.pose().y));
    const layout::SafeRegion& region = builder.model().region;
    const std::vector<world::Ring> rings = region_rings(region);
    s.coverage = truth->fraction_inside(rings);
    s.path_m = robot.odometer_m();
    s.curve.push_back({static_cast<double>(s.views), s.path_m, s.coverage});
    if (s.views >= pp.exploration.max_views) break;

    const auto t0 = std::chrono::steady_clock::now();
    nbv::NbvPlanner::walls(builder.model(), walls);
    const nbv::Plan next = o.strategy == "nbv"
                               ? nbv_planner.plan(region, robot_estimate.translation(), visited, walls)
                               : frontier_planner.plan(region, robot_estimate.translation(), visited);
    plan_s.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
    if (next.status != nbv::PlanStatus::kGoal) {
      s.stop = nbv::describe(next.status);
      break;
    }
    // F's frame to the odometry frame (here the simulator's): odometry * estimate^-1, inverted.
    const core::Pose2 to_odometry = odometry.compose(estimate.inverse());
    bool hit = false;
    for (std::size_t i = 1; i < next.path.size() && !hit; ++i) {
      const core::Vec2 w = to_odometry.apply(next.path[i]);
      hit = !drive_to(robot, {w.x, w.y}, pp.exploration);
    }
    if (hit) {
      visited.push_back(next.goal);  // a goal that could not be reached is not chosen again
      log << "nbvscout bench-explore: collision at view " << s.views << " at " << robot.pose().x << ","
          << robot.pose().y << " driving to " << next.goal.x << "," << next.goal.y << " (" << next.path.size()
          << " waypoints:";
      for (const core::Vec2& w : next.path) log << " " << w.x << "," << w.y;
      log << ")\n";
    }
  }
  s.collisions = robot.collisions();
  if (!plan_s.empty()) s.plan_ms_p95 = layout::error_stats(plan_s).p95 * 1e3;

  nlohmann::json report;
  report["map"] = o.map.filename().string();
  report["strategy"] = o.strategy;
  report["views"] = s.views;
  report["path_m"] = s.path_m;
  report["coverage"] = s.coverage;
  report["curve"] = s.curve;
  report["positions"] = positions;
  report["plan_ms_p95"] = s.plan_ms_p95;
  report["collisions"] = s.collisions;
  report["stop"] = s.stop;
  report["pose_error_max_m"] = s.pose_error_max_m;
  report["start"] = {start.x, start.y, start.theta};
  report["max_range_m"] = wc.laser.max_range_m;
  report["incidence_rad"] = wc.laser.incidence_limit_rad;
  report["views_to_95"] = nullptr;
  report["path_m_to_95"] = nullptr;
  for (const std::vector<double>& c : s.curve) {
    if (c[2] >= 0.95) {
      report["views_to_95"] = c[0];
      report["path_m_to_95"] = c[1];
      break;
    }
  }
  log << "bench-explore " << report["map"].get<std::string>() << " " << o.strategy << ": " << s.views << " views, "
      << s.path_m << " m, coverage " << s.coverage << ", plan p95 " << s.plan_ms_p95 << " ms, collisions "
      << s.collisions << ", stop " << s.stop << ", max pose error " << s.pose_error_max_m << " m\n";
  bool io_ok = true;
  if (!o.out.empty()) {
    std::ofstream out(o.out);
    if (out) out << report.dump(1) << "\n";
    if (!out) {
      log << "nbvscout bench-explore: cannot write " << o.out.string() << "\n";
      io_ok = false;
    }
  }
  if (!o.svg.empty()) {
    std::ofstream out(o.svg);
    if (out) layout::write_svg(builder.model(), out);
    if (!out) {
      log << "nbvscout bench-explore: cannot write " << o.svg.string() << "\n";
      io_ok = false;
    }
  }
  const int code = s.collisions > 0 ? 1 : (io_ok ? 0 : 1);
  if (summary != nullptr) {
    s.region = builder.model().region;
    s.position = estimate.compose(to_layout(wc.sensor_mount).inverse()).translation();
    s.visited = visited;
    *summary = std::move(s);
  }
  return code;
}

}  // namespace nbvscout::cli
