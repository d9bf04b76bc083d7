#include "sim/explore_bench/bench_explore.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <fstream>
#include <memory>
#include <numbers>
#include <ostream>
#include <sstream>
#include <utility>

#include "offboard/cli/same_file_guard.hpp"
#include "offboard/explorer/exploration_session.hpp"
#include "offboard/explorer/link_model_adapter.hpp"
#include "offboard/explorer/model_record.hpp"
#include "offboard/layout/layout_config.hpp"
#include "offboard/layout/millimetres.hpp"
#include "offboard/layout/model_svg.hpp"
#include "offboard/layout/relative_pose_error.hpp"
#include "sim/explore_bench/wall_deviation.hpp"
#include "offboard/nbv/planner_config.hpp"
#include "sim/explore_bench/simulated_robot.hpp"
#include "sim/world/diff_drive_robot.hpp"
#include "sim/world/floor_plan.hpp"
#include "sim/world/reachable_area.hpp"
#include "sim/world/simulated_laser.hpp"
#include "sim/world/world_config.hpp"

namespace nbvscout::explore_bench {

namespace {

constexpr std::uint64_t kRobotBoot = 1;       // one robot boot for the whole run
constexpr double kSecondsPerView = 600.0;    // simulated-time budget per allowed view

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

std::optional<nbv::Strategy> parse_strategy(const std::string& s) {
  if (s == "nbv") return nbv::Strategy::kNbv;
  if (s == "nearest-frontier") return nbv::Strategy::kNearestFrontier;
  if (s == "explore-lite") return nbv::Strategy::kExploreLite;
  return std::nullopt;
}

// F's rings in the map frame: F's frame is the odometry frame, whose origin is the power-on pose `start`.
std::vector<world::Ring> region_rings(const layout::SafeRegion& region, const core::Pose2& start) {
  std::vector<world::Ring> out;
  for (const layout::LabelledRing& ring : region.rings) {
    world::Ring r;
    for (const ClipperLib::IntPoint& p : ring.path) r.push_back(start.apply(core::Vec2{layout::to_m(p.X), layout::to_m(p.Y)}));
    out.push_back(std::move(r));
  }
  return out;
}

}  // namespace

void add_bench_explore_options(CLI::App& app, BenchExploreOptions& o) {
  app.add_option("--map", o.map, "floor plan: ROS map_server YAML or HouseExpo JSON")->required()->check(CLI::ExistingFile);
  app.add_option("--strategy", o.strategy, "nbv, nearest-frontier or explore-lite (default: the planner config's strategy)")
      ->check(CLI::IsMember({"nbv", "nearest-frontier", "explore-lite"}));
  app.add_option("--start", o.start, "start pose x,y,yaw (m, m, rad); default: the map's suggested start");
  app.add_option("--seed", o.seed, "seed of the planner's sampler and the laser noise");
  app.add_option("--out", o.out, "report JSON");
  app.add_option("--svg", o.svg, "drawing of the final layout");
  app.add_option("--world-config", o.world_config, "world YAML (default: built-in = config/world.yaml)")
      ->check(CLI::ExistingFile);
  app.add_option("--layout-config", o.layout_config, "layout YAML (default: built-in = config/layout.yaml)")
      ->check(CLI::ExistingFile);
  app.add_option("--planner-config", o.planner_config, "planner YAML (default: built-in = config/planner.yaml)")
      ->check(CLI::ExistingFile);
  app.add_option("--max-range-m", o.max_range_m,
                 "R of the sensing model: the robot's, the layout's and the planner's; the laser keeps its physical "
                 "range (m)");
  app.add_option("--incidence-rad", o.incidence_rad, "eta for the laser, the layout and the planner (rad)");
  app.add_option("--max-views", o.max_views, "stop after this many 360 deg views");
  app.add_option("--odometry-scale-error", o.odometry_scale_error,
                 "odometry reads every metre 1 + this long (default 0: the HIL drives' exact odometry)");
  app.add_option("--odometry-turn-error", o.odometry_turn_error, "odometry reads every turn 1 + this large");
  app.add_option("--odometry-drift-rad-per-m", o.odometry_drift_rad_per_m,
                 "odometry's heading creeps this much per metre driven (rad/m)");
  app.add_flag("--no-track", o.no_track,
               "explorer.track_while_driving off: no scans streamed and aligned while driving (the comparison)");
}

int run_bench_explore(const BenchExploreOptions& o, std::ostream& log, BenchExploreSummary* summary) {
  const char* const me = "nbvscout-bench-explore: ";
  if (const std::string e = cli::output_overwrites_input({{"--map", o.map},
                                                          {"--world-config", o.world_config},
                                                          {"--layout-config", o.layout_config},
                                                          {"--planner-config", o.planner_config}},
                                                         {{"--out", o.out}, {"--svg", o.svg}});
      !e.empty()) {
    log << me << e << "\n";
    return 2;
  }
  std::string error;
  // Each config file given replaces the built-in default (= the file in config/).
  const auto load = [&](const std::filesystem::path& file, auto loader, auto& out) {
    if (file.empty()) return true;
    auto c = loader(file, error);
    if (c) out = std::move(*c);
    return c.has_value();
  };
  world::WorldConfig wc;
  layout::LayoutConfig lc;
  nbv::PlannerParams pp;
  if (!load(o.world_config, world::load_world_config, wc) || !load(o.layout_config, layout::load_layout_config, lc) ||
      !load(o.planner_config, nbv::load_planner_config, pp)) {
    log << me << error << "\n";
    return 2;
  }
  if (!o.strategy.empty()) {
    const std::optional<nbv::Strategy> s = parse_strategy(o.strategy);
    if (!s) {
      log << me << "--strategy must be nbv, nearest-frontier or explore-lite\n";
      return 2;
    }
    pp.strategy = *s;
  }
  // R: the sensing model's range. The laser keeps world.yaml's physical
  // range, as an LMS configured for a shorter R still sees beyond it.
  const double max_range_m = o.max_range_m ? *o.max_range_m : wc.laser.max_range_m;
  pp.sensing.max_range_m = max_range_m;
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
  lc.layout.sensing.max_range_m = max_range_m;
  pp.sensing.min_range_m = wc.laser.min_range_m;
  pp.path.robot_radius_m = wc.robot_radius_m;
  if (const world::LaserParamError e = world::validate(wc.laser); e != world::LaserParamError::kOk) {
    log << me << world::describe(e) << "\n";
    return 2;
  }
  if (const std::string_view e = layout::validate(lc.layout); !e.empty()) {
    log << me << e << "\n";
    return 2;
  }
  if (const std::string_view e = nbv::validate(pp); !e.empty()) {
    log << me << e << "\n";
    return 2;
  }
  // The NBV process's explorer section: its defaults (config/offboard.yaml),
  // max_views from the planner's exploration.max_views as offboard_config
  // takes it, the sensor mount the world's.
  explorer::ExplorerParams ep;
  ep.max_views = pp.exploration.max_views;
  ep.sensor_mount = wc.sensor_mount;
  if (o.no_track) ep.track_while_driving = false;
  if (const std::string_view e = explorer::validate(ep); !e.empty()) {
    log << me << e << "\n";
    return 2;
  }
  if (const std::string e = explorer::validate_with_path_clearance(ep, pp.path.clearance_m); !e.empty()) {
    log << me << e << "\n";
    return 2;
  }

  std::optional<world::FloorPlan> plan = world::FloorPlan::load(o.map, wc.map, error);
  if (!plan) {
    log << me << error << "\n";
    return 1;
  }
  core::Pose2 start;
  if (!o.start.empty()) {
    const std::optional<core::Pose2> s = parse_start(o.start);
    if (!s) {
      log << me << "--start must be x,y,yaw (got '" << o.start << "')\n";
      return 2;
    }
    start = *s;
  } else {
    const std::optional<core::Vec2> s = world::suggest_start(*plan, wc.robot_radius_m, 0.5 * max_range_m);
    if (!s) {
      log << me << "the robot fits nowhere in " << o.map.string() << "\n";
      return 1;
    }
    start = {s->x, s->y, 0.0};
  }
  const std::optional<world::ReachableArea> truth =
      world::ReachableArea::compute(*plan, {start.x, start.y}, wc.robot_radius_m, error);
  if (!truth) {
    log << me << error << "\n";
    return 1;
  }
  world::DiffDriveRobot body(*plan, wc.robot_radius_m);
  if (body.place(start) != world::PlaceStatus::kOk) {
    log << me << "the robot does not fit at the start " << start.x << "," << start.y << "\n";
    return 1;
  }
  world::SimulatedLaser laser(plan->index(), wc.laser);
  SimulatedRobotParams rp;
  rp.fit = lc.fit;
  rp.sensing = app::SensingModel{wc.laser.min_range_m, max_range_m, lc.layout.sensing.max_incidence_rad};
  rp.sensor_mount = wc.sensor_mount;
  rp.fov_rad = wc.laser.field_of_view_rad;
  rp.beams = pp.exploration.beams;
  rp.odometry_scale_error = o.odometry_scale_error;
  rp.odometry_turn_error = o.odometry_turn_error;
  rp.odometry_drift_rad_per_m = o.odometry_drift_rad_per_m;
  SimulatedRobot robot(body, laser, rp);

  explorer::ExplorationSession session(ep, lc.layout, pp);
  explorer::LinkModelAdapter adapter(lc.layout.local, ep.beam_increment_rad);
  auto model = std::make_unique<link::LocalModel>();
  layout::LocalModel local;
  std::vector<std::uint8_t> bytes;

  BenchExploreSummary s;
  std::vector<double> plan_s;
  std::uint32_t plans_seen = 0;
  std::uint32_t command_id = 0;
  explorer::Output out;
  RobotOutput robot_out;
  // The session's output: commands to the robot, views done to the report.
  std::vector<double> optimise_s;  // solve + re-merge of every pose graph optimisation
  std::uint32_t optimisations_seen = 0;
  std::size_t optimise_nodes = 0;
  // The true sensor pose of every view-stop model the session took, by layout step.
  std::vector<core::Pose2> stop_truth;
  const auto handle = [&]() {
    if (session.plans() != plans_seen) {
      plans_seen = session.plans();
      plan_s.push_back(session.last_plan_s());
    }
    for (link::Command c : out.commands) {
      c.command_id = ++command_id;  // as the LinkServer numbers them
      robot.command(c);
    }
    for (const explorer::SessionRecord& r : out.records) {
      if (r.kind == explorer::SessionRecordKind::kGoalFailed) {
        log << me << "goal (" << r.point.x << ", " << r.point.y << ") given up after view " << s.views << " (t "
            << robot.time_s() << " s, the robot at " << body.pose().x << "," << body.pose().y << " true): " << r.reason
            << "\n";
      }
    }
    if (session.optimisations() != optimisations_seen) {
      optimisations_seen = session.optimisations();
      const layout::GraphReport& g = session.last_optimisation();
      optimise_s.push_back(g.solve.seconds + g.remerge_s);
      optimise_nodes = g.nodes;
    }
    for (const explorer::ViewDone& v : out.views_done) {
      ++s.views;
      const core::Pose2 odom = robot.true_odometry();
      s.pose_error_max_m = std::max(s.pose_error_max_m, core::norm(v.position - odom.translation()));
      s.positions.push_back(body.pose().translation());
      s.sensing_positions.push_back(v.position);
      s.coverage = truth->fraction_inside(region_rings(session.model().region, start));
      s.curve.push_back({static_cast<double>(s.views), v.path_m, s.coverage});
    }
    out.clear();
  };
  session.on_connected(0.0, kRobotBoot, out);
  handle();
  const double budget_s = kSecondsPerView * static_cast<double>(ep.max_views);
  s.stop = "timeout";
  while (!session.finished() && robot.time_s() < budget_s) {
    robot_out.clear();
    const std::uint32_t collisions = robot.collisions();
    robot.step(robot_out);
    const double t = robot.time_s();
    if (robot.collisions() != collisions) {
      log << me << "collision at view " << s.views << " at " << body.pose().x << "," << body.pose().y << " (t " << t
          << " s) driving to " << (session.goal() ? session.goal()->x : 0.0) << ","
          << (session.goal() ? session.goal()->y : 0.0) << " (F's frame)\n";
    }
    for (const link::LocalModel& sent : robot_out.models) {
      // What nbvscout-nbv does with a received model: the journal's bytes
      // decoded, converted by the adapter, handed to the session.
      std::uint64_t boot = 0;
      if (!explorer::encode_model_record(kRobotBoot, sent, bytes, error) ||
          !explorer::decode_model_record(bytes, boot, *model, error)) {
        log << me << "model " << sent.model_seq << ": " << error << " (left out)\n";
        continue;
      }
      if (!adapter.convert(*model, local)) {
        if (model->view_stop != 0) {
          log << me << "model " << model->model_seq << ": its sensing model is not usable (left out)\n";
          continue;
        }
        local = layout::LocalModel{};
      }
      if (model->view_stop != 0 && !session.relocalising()) {
        stop_truth.push_back(robot.true_odometry().compose(ep.sensor_mount));  // view stops are taken at rest
      }
      session.on_model(t, explorer::ModelEvent{model->model_seq, model->view_stop, model->odometry, &local, boot}, out);
      handle();
    }
    for (const link::Status& st : robot_out.statuses) {
      session.on_status(t, explorer::StatusEvent{st.odometry, st.state, st.faults}, out);
      handle();
    }
    session.on_tick(t, out);
    handle();
  }
  if (session.finished()) {
    s.stop = session.stop_reason();
  } else {
    log << me << "simulated-time budget spent in phase " << explorer::describe(session.phase()) << ": "
        << session.message() << "\n";
  }
  // The final layout's views (after the pose graph's last optimisation) against the truth.
  for (const layout::MergedView& v : session.model().views) {
    if (v.step < stop_truth.size()) {
      s.view_error_max_m = std::max(s.view_error_max_m, core::norm(v.pose.translation() - stop_truth[v.step].translation()));
      const core::Pose2& t = stop_truth[v.step];
      s.view_errors.push_back({static_cast<double>(v.step), v.pose.x - t.x, v.pose.y - t.y, core::wrap_angle(v.pose.theta - t.theta)});
    }
  }
  {
    // The final layout's walls against the floor plan's (2 cm samples; 5 cm, issue 16's bound).
    const WallDeviationResult w = WallDeviation(*plan, start, 0.02).measure(session.model(), 0.05);
    s.wall_deviation_max_m = w.max_m;
    s.wall_beyond_5cm_m = w.beyond_m;
  }
  s.optimisations = session.optimisations();
  if (!optimise_s.empty()) {
    const layout::ErrorStats st = layout::error_stats(optimise_s);
    s.optimise_ms_p95 = st.p95 * 1e3;
    s.optimise_ms_max = st.max * 1e3;
    s.optimise_nodes = optimise_nodes;
  }
  s.loop_closures = session.graph().loop_edges();
  s.loops_gated = session.graph().loops_gated();
  s.simulated_s = robot.time_s();
  s.path_m = session.path_m();
  s.collisions = robot.collisions();
  s.protective_stops = robot.protective_stops();
  s.models_streamed = session.models_streamed();
  s.models_tracked = session.models_tracked();
  s.models_gated = session.models_gated();
  if (!plan_s.empty()) s.plan_ms_p95 = layout::error_stats(plan_s).p95 * 1e3;

  const auto points = [](const std::vector<core::Vec2>& v) {
    nlohmann::json a = nlohmann::json::array();
    for (const core::Vec2& p : v) a.push_back({p.x, p.y});
    return a;
  };
  nlohmann::json report;
  report["map"] = o.map.filename().string();
  report["strategy"] = nbv::describe(pp.strategy);
  report["views"] = s.views;
  report["path_m"] = s.path_m;
  report["coverage"] = s.coverage;
  report["curve"] = s.curve;
  report["positions"] = points(s.positions);
  report["sensing_positions"] = points(s.sensing_positions);
  report["plan_ms_p95"] = s.plan_ms_p95;
  report["collisions"] = s.collisions;
  report["protective_stops"] = s.protective_stops;
  report["models_streamed"] = s.models_streamed;
  report["models_tracked"] = s.models_tracked;
  report["models_gated"] = s.models_gated;
  report["stop"] = s.stop;
  report["pose_error_max_m"] = s.pose_error_max_m;
  report["view_error_max_m"] = s.view_error_max_m;
  report["view_errors"] = s.view_errors;  // [step, dx m, dy m, dtheta rad] per final view
  report["wall_deviation_max_m"] = s.wall_deviation_max_m;
  report["wall_beyond_5cm_m"] = s.wall_beyond_5cm_m;
  report["loop_closures"] = s.loop_closures;
  report["loops_gated"] = s.loops_gated;
  report["optimisations"] = s.optimisations;
  report["optimise_ms_p95"] = s.optimise_ms_p95;
  report["optimise_ms_max"] = s.optimise_ms_max;
  report["optimise_nodes"] = s.optimise_nodes;
  report["simulated_s"] = s.simulated_s;
  report["start"] = {start.x, start.y, start.theta};
  report["max_range_m"] = max_range_m;
  report["laser_max_range_m"] = wc.laser.max_range_m;
  report["incidence_rad"] = wc.laser.incidence_limit_rad;
  nlohmann::json closed = nlohmann::json::array();  // as nbvscout-nbv's report.json (F's frame)
  for (const nbv::ClosedEdge& c : session.closed_edges()) {
    closed.push_back({{"a", {c.a.x, c.a.y}}, {"b", {c.b.x, c.b.y}}, {"length_m", core::norm(c.b - c.a)},
                      {"reason", nbv::describe(c.reason)},
                      {"best_incidence_deg", c.best_incidence_rad * 180.0 / std::numbers::pi}});
  }
  report["closed_free_edges"] = closed;
  report["views_to_95"] = nullptr;
  report["path_m_to_95"] = nullptr;
  for (const std::vector<double>& c : s.curve) {
    if (c[2] >= 0.95) {
      report["views_to_95"] = c[0];
      report["path_m_to_95"] = c[1];
      break;
    }
  }
  log << "bench-explore " << report["map"].get<std::string>() << " " << nbv::describe(pp.strategy) << ": " << s.views
      << " views, " << s.path_m << " m, coverage " << s.coverage << ", plan p95 " << s.plan_ms_p95
      << " ms, collisions " << s.collisions << ", protective stops " << s.protective_stops << ", stop " << s.stop << ", max pose error " << s.pose_error_max_m << " m, max view error " << s.view_error_max_m << " m, wall deviation max " << s.wall_deviation_max_m
      << " m (" << s.wall_beyond_5cm_m << " m of wall beyond 5 cm), loop closures " << s.loop_closures << " (" << s.loops_gated << " gated), optimisations " << s.optimisations << " (solve + re-merge p95 "
      << s.optimise_ms_p95 << " ms, max " << s.optimise_ms_max << " ms, last on " << s.optimise_nodes
      << " views), simulated " << s.simulated_s << " s\n";
  bool io_ok = true;
  if (!o.out.empty()) {
    std::ofstream f(o.out);
    if (f) f << report.dump(1) << "\n";
    if (!f) {
      log << me << "cannot write " << o.out.string() << "\n";
      io_ok = false;
    }
  }
  if (!o.svg.empty()) {
    std::ofstream f(o.svg);
    if (f) layout::write_svg(session.model(), f);
    if (!f) {
      log << me << "cannot write " << o.svg.string() << "\n";
      io_ok = false;
    }
  }
  const int code = s.collisions > 0 ? 1 : (io_ok ? 0 : 1);
  if (summary != nullptr) {
    s.region = session.model().region;
    s.position = session.robot_pose().translation();
    s.visited = session.visited();
    for (const core::Vec2& g : session.failed_goals()) s.visited.push_back(g);
    *summary = std::move(s);
  }
  return code;
}

}  // namespace nbvscout::explore_bench
