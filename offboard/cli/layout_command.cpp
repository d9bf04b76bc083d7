#include "offboard/cli/layout_command.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <map>
#include <memory>
#include <numbers>
#include <optional>
#include <span>
#include <cstdint>
#include <ostream>
#include <vector>

#include "offboard/cli/same_file_guard.hpp"
#include "offboard/explorer/explorer_params.hpp"
#include "offboard/explorer/link_model_adapter.hpp"
#include "offboard/layout/layout_builder.hpp"
#include "offboard/layout/layout_config.hpp"
#include "offboard/layout/model_json.hpp"
#include "offboard/layout/model_svg.hpp"
#include "offboard_link/local_model.hpp"
#include "onboard/fit/scan_fitter.hpp"
#include "onboard/fit_link/fit_to_link.hpp"

namespace nbvscout::cli {

namespace {

core::Pose2 to_pose(const core::Pose2& p) { return core::Pose2{p.x, p.y, p.theta}; }

bool write_tum(const std::filesystem::path& path, const std::vector<double>& stamps,
               const std::vector<core::Pose2>& poses) {
  std::ofstream out(path);
  if (!out) return false;
  out << std::setprecision(15);
  for (std::size_t i = 0; i < poses.size(); ++i) {
    const core::Pose2& p = poses[i];
    out << stamps[i] << ' ' << p.x << ' ' << p.y << " 0 0 0 " << std::sin(0.5 * p.theta) << ' '
        << std::cos(0.5 * p.theta) << '\n';
  }
  out.flush();
  return static_cast<bool>(out);
}

// One line per scan; the error columns are E = (G_{i-1}^-1 G_i)^-1 (X_{i-1}^-1 X_i)
// in the frame of the corrected step (x along the robot's heading).
bool write_steps(const std::filesystem::path& path, const std::vector<double>& stamps,
                 const std::vector<layout::StepReport>& reports, const std::vector<core::Pose2>& estimate,
                 const std::vector<core::Pose2>& truth, const std::vector<core::Pose2>& odometry) {
  std::ofstream out(path);
  if (!out) return false;
  out << "step,t,aligned,reliable,merged,reason,parallel,along,matched_m,usable_m,quality,rms_m,hypotheses,"
         "align_ms,merge_ms,edges_out,x,y,theta,err_x_m,err_y_m,err_theta_rad,odo_err_x_m,odo_err_y_m,"
         "odo_err_theta_rad\n";
  out << std::setprecision(10);
  for (std::size_t i = 0; i < reports.size(); ++i) {
    const layout::StepReport& r = reports[i];
    const layout::AlignmentResult& a = r.alignment;
    core::Pose2 e;
    core::Pose2 eo;
    if (i > 0) {
      const core::Pose2 g = truth[i - 1].between(truth[i]);
      e = g.between(estimate[i - 1].between(estimate[i]));
      eo = g.between(odometry[i - 1].between(odometry[i]));
    }
    const char* along = a.along == layout::AlongSource::kLines       ? "lines"
                        : a.along == layout::AlongSource::kEndpoints ? "endpoints"
                                                                     : "odometry";
    out << r.step << ',' << stamps[i] << ',' << r.aligned << ',' << a.reliable << ',' << r.merged << ",\""
        << a.reason << "\"," << a.parallel << ',' << along << ',' << a.matched_m << ',' << a.usable_m << ','
        << a.quality << ',' << a.rms_m << ',' << a.hypotheses << ',' << r.align_s * 1e3 << ',' << r.merge_s * 1e3
        << ',' << r.merge.output_edges << ',' << a.pose.x << ',' << a.pose.y << ',' << a.pose.theta << ',' << e.x
        << ',' << e.y << ',' << e.theta << ',' << eo.x << ',' << eo.y << ',' << eo.theta << '\n';
  }
  out.flush();
  return static_cast<bool>(out);
}

double median_ms(std::vector<double> v) {
  if (v.empty()) return 0.0;
  return layout::error_stats(std::move(v)).median * 1e3;
}

void print_rpe(std::ostream& log, const char* name, const layout::RelativePoseError& e) {
  constexpr double kDeg = 180.0 / std::numbers::pi;
  log << "  " << std::left << std::setw(10) << name << std::right << std::fixed << std::setprecision(2)
      << " translation median " << std::setw(6) << e.translation_m.median * 100.0 << " cm, p95 " << std::setw(6)
      << e.translation_m.p95 * 100.0 << " cm | rotation median " << std::setprecision(3) << std::setw(6)
      << e.rotation_rad.median * kDeg << " deg, p95 " << std::setw(6) << e.rotation_rad.p95 * kDeg << " deg\n"
      << std::defaultfloat << std::setprecision(6);
}

double shrunk_area_m2(const layout::SafeRegion& region, double radius_m) {
  double a = 0.0;
  for (const ClipperLib::Path& p : region.shrunk(radius_m)) a += ClipperLib::Area(p);
  return a * 1e-6;
}

}  // namespace

CLI::App* add_layout_command(CLI::App& app, LayoutOptions& options) {
  CLI::App* cmd = app.add_subcommand(
      "layout",
      "Build the layout model of a building from a CARMEN log through the production input\n"
      "path: scans through the onboard fitter, the link models the robot sends, the NBV\n"
      "process's local models (safe regions), alignment seeded by the log's raw ODOM lines,\n"
      "merging, the pose graph of the views (loop closures, optimisation, re-merge). Prints\n"
      "the per-step relative pose error and the absolute trajectory error against the\n"
      "corrected poses, online and after the optimisation, next to raw odometry's. Parameters come from --config (YAML, see config/layout.yaml, whose\n"
      "values are also the built-in defaults).");
  cmd->add_option("--carmen", options.carmen, "CARMEN log, plain or .gz")->required()->check(CLI::ExistingFile);
  cmd->add_option("--out", options.out, "model, JSON");
  cmd->add_option("--svg", options.svg, "drawing of the model, SVG");
  cmd->add_option("--trajectory", options.trajectory, "estimated pose of every scan after the optimisation, TUM format");
  cmd->add_option("--groundtruth", options.groundtruth, "the log's corrected pose of every scan, TUM format");
  cmd->add_option("--config", options.config, "parameters, YAML")->check(CLI::ExistingFile);
  cmd->add_option("--steps", options.steps,
                  "per-step CSV: alignment figures, timings, and the step's error against the corrected poses");
  const std::map<std::string, carmen::BearingConvention> conventions{
      {"start", carmen::BearingConvention::kStartAtMinus90}, {"centred", carmen::BearingConvention::kCentred}};
  // IsMember (a transform, so it runs first) checks and names the words; the
  // transformer then maps them to the enum (its own description and errors
  // would print the enum's bytes).
  cmd->add_option("--bearing", options.convention, "bearing convention for 180/360-beam logs (see `fit --help`)")
      ->transform(CLI::CheckedTransformer(conventions, CLI::ignore_case).description(""))
      ->transform(CLI::IsMember(std::vector<std::string>{"start", "centred"}, CLI::ignore_case))
      ->type_name("TEXT")
      ->default_str("start");
  const std::map<std::string, OdometryPairing> pairings{{"auto", OdometryPairing::kAuto},
                                                        {"timestamp", OdometryPairing::kTimestamp},
                                                        {"order", OdometryPairing::kFileOrder}};
  cmd->add_option("--pair", options.pairing, "scan-to-ODOM pairing: auto, timestamp or order (file order)")
      ->transform(CLI::CheckedTransformer(pairings, CLI::ignore_case).description(""))
      ->transform(CLI::IsMember(std::vector<std::string>{"auto", "timestamp", "order"}, CLI::ignore_case))
      ->type_name("TEXT")
      ->default_str("auto");
  cmd->add_option("--max-range", options.max_range_m, "readings at or beyond this are no return, metres")
      ->capture_default_str()
      ->check(CLI::Range(0.1, 1000.0));
  cmd->add_option("--first", options.first, "first scan to use")->capture_default_str();
  cmd->add_option("--limit", options.limit, "number of scans to use (0: all)")->capture_default_str();
  cmd->add_option("--optimise-every", options.optimise_every,
                  "optimise the pose graph on a loop closure once this many scans were merged since the last time "
                  "(and at the end)")
      ->capture_default_str()
      ->check(CLI::Range(std::size_t{1}, std::size_t{1000000}));
  cmd->add_flag("--verbose", options.verbose, "print every unreliable alignment");
  cmd->add_flag("--print-config", options.print_config, "print the parameters in effect (YAML) and stop");
  return cmd;
}

int run_layout(const LayoutOptions& options, std::ostream& log, LayoutSummary* summary_out) {
  if (const std::string e = output_overwrites_input({{"--carmen", options.carmen}, {"--config", options.config}},
                                                    {{"--out", options.out},
                                                     {"--svg", options.svg},
                                                     {"--trajectory", options.trajectory},
                                                     {"--groundtruth", options.groundtruth},
                                                     {"--steps", options.steps}});
      !e.empty()) {
    log << "nbvscout layout: " << e << "\n";
    return 2;
  }
  layout::LayoutConfig config;
  if (!options.config.empty()) {
    std::string error;
    std::optional<layout::LayoutConfig> c = layout::load_layout_config(options.config, error);
    if (!c) {
      log << "nbvscout layout: " << error << "\n";
      return 2;
    }
    config = *c;
  } else if (const std::string_view e = layout::validate(config.layout); !e.empty()) {
    log << "nbvscout layout: " << e << "\n";
    return 2;
  }
  if (options.print_config) {
    log << layout::dump_layout_config(config);
    return 0;
  }
  std::string error;
  const std::optional<carmen::Log> data = carmen::read_log(options.carmen, error);
  if (!data) {
    log << "nbvscout layout: " << error << "\n";
    return 1;
  }
  for (const carmen::ParseError& e : data->errors) log << options.carmen.string() << ":" << e.line << ": " << e.message << "\n";
  if (data->scans.empty()) {
    log << "nbvscout layout: " << carmen::describe_no_scans(*data, options.carmen) << "\n";
    return 3;
  }
  const PairedOdometry odometry = pair_odometry(*data, options.pairing);

  // The production input path: the robot's fitter, the wire model as the
  // robot builds it (onboard/fit_link), encoded and decoded as the link
  // carries it, then the NBV process's LinkModelAdapter (at offboard.yaml's
  // default bearing step) and the session's merge (add_at at the estimate
  // composed with the odometry increment).
  auto fitter = std::make_unique<fit::ScanFitter>(config.fit);
  auto fitted = std::make_unique<fit::FitResult>();
  auto scan = std::make_unique<core::Scan>();
  auto sent = std::make_unique<link::LocalModel>();
  auto received = std::make_unique<link::LocalModel>();
  std::vector<std::uint8_t> wire(link::max_local_model_bytes());
  const fit_link::SensingLimits sensing{config.layout.sensing.min_range_m, config.layout.sensing.max_range_m,
                                        config.layout.sensing.max_incidence_rad};
  explorer::LinkModelAdapter adapter(config.layout.local, explorer::ExplorerParams{}.beam_increment_rad);
  layout::LayoutBuilder builder(config.layout);
  layout::LocalModel local;
  std::optional<core::Pose2> estimate_pose;
  core::Pose2 previous_odometry;

  LayoutSummary s;
  s.odometry_missing = odometry.missing;
  std::vector<double> stamps;
  std::vector<core::Pose2> estimate;
  std::vector<core::Pose2> truth;
  std::vector<core::Pose2> odo;
  std::vector<double> align_s;
  std::vector<double> merge_s;
  std::vector<double> step_s;
  std::vector<double> loop_s;
  std::size_t merged_since_optimisation = 0;
  std::map<std::string, std::size_t> reasons;
  std::vector<layout::StepReport> reports;
  double rms_sum = 0.0;
  std::size_t rms_n = 0;
  std::optional<core::Pose2> last_odometry;
  const std::size_t end = options.limit == 0 ? data->scans.size()
                                             : std::min(data->scans.size(), options.first + options.limit);
  for (std::size_t i = options.first; i < end; ++i) {
    const carmen::LaserRecord& rec = data->scans[i];
    if (odometry.per_scan[i]) last_odometry = odometry.per_scan[i];
    if (!last_odometry) {
      ++s.skipped;
      continue;
    }
    if (!carmen::to_scan(rec, options.convention, options.max_range_m, *scan)) {
      log << options.carmen.string() << ":" << rec.line << ": scan has " << rec.ranges.size()
          << " beams; the fitter takes 2.." << core::Scan::capacity() << "\n";
      ++s.skipped;
      continue;
    }
    fitter->fit(*scan, *fitted);
    if (!fit_link::to_local_model(*scan, *fitted, rec.timestamp, *last_odometry, sensing, 0, *sent)) {
      ++s.truncated;
    }
    const link::EncodeResult encoded = link::encode_local_model(*sent, wire);
    if (encoded.status != link::CodecStatus::kOk ||
        link::decode_local_model(std::span<const std::uint8_t>(wire.data(), encoded.size), *received) !=
            link::CodecStatus::kOk ||
        !adapter.convert(*received, local)) {
      log << options.carmen.string() << ":" << rec.line << ": the scan's link model cannot be sent or used\n";
      ++s.skipped;
      continue;
    }
    const core::Pose2 odometry_pose = to_pose(received->odometry);
    const core::Pose2 prior =
        estimate_pose ? estimate_pose->compose(previous_odometry.between(odometry_pose)) : odometry_pose;
    const layout::StepReport r = builder.add_at(local, prior, estimate_pose.has_value());
    estimate_pose = r.alignment.pose;
    previous_odometry = odometry_pose;
    if (r.merged && builder.graph_enabled()) loop_s.push_back(r.loop_s);
    if (r.merged) ++merged_since_optimisation;
    if (builder.optimisation_due() && merged_since_optimisation >= options.optimise_every) {
      merged_since_optimisation = 0;
      // A loop closed: the views move now (later alignments use them); F is
      // rebuilt once, at the end.
      const layout::GraphReport g = builder.optimise(false);
      ++s.optimisations;
      s.optimise_total_s += g.solve.seconds;
      estimate_pose = builder.model().path.back().pose;
    }
    reports.push_back(r);
    ++s.scans;
    stamps.push_back(rec.timestamp);
    estimate.push_back(r.alignment.pose);
    truth.push_back(to_pose(rec.pose));
    odo.push_back(to_pose(*last_odometry));
    if (r.merged) ++s.merged;
    if (r.aligned) {
      align_s.push_back(r.align_s);
      if (!r.alignment.reliable) {
        ++s.unreliable;
        ++reasons[std::string(r.alignment.reason)];
        if (options.verbose) {
          log << "  scan " << i << " (line " << rec.line << "): unreliable, " << r.alignment.reason << " (matched "
              << r.alignment.matched_m << " of " << r.alignment.usable_m << " m, rms " << r.alignment.rms_m << " m)\n";
        }
      } else {
        rms_sum += r.alignment.rms_m;
        ++rms_n;
        if (r.alignment.parallel && r.alignment.along == layout::AlongSource::kEndpoints) ++s.parallel_endpoints;
        if (r.alignment.parallel && r.alignment.along == layout::AlongSource::kOdometry) ++s.parallel_odometry;
      }
    }
    if (r.merged) merge_s.push_back(r.merge_s);
    if (r.aligned) step_s.push_back(r.align_s + r.merge_s);
  }
  std::string final_solve;
  if (builder.graph_enabled()) {
    const layout::GraphReport g = builder.optimise(true);
    final_solve = g.solve.message;
    ++s.optimisations;
    s.optimise_total_s += g.solve.seconds;
    s.final_optimise_s = g.solve.seconds;
    s.final_remerge_s = g.remerge_s;
    s.final_max_shift_m = g.max_shift_m;
    s.graph_nodes = builder.graph().nodes();
    s.graph_edges = builder.graph().edges().size();
    s.loop_edges = builder.graph().loop_edges();
    s.loops_gated = builder.graph().loops_gated();
    if (!g.solve.ok) log << "nbvscout layout: the pose graph optimisation failed: " << g.solve.message << "\n";
  }
  const layout::LayoutModel& model = builder.model();
  // One path entry per add_at, so per kept scan: the poses after the last optimisation.
  std::vector<core::Pose2> optimised;
  for (const layout::SensingPosition& p : model.path) optimised.push_back(p.pose);
  s.estimate = layout::relative_pose_error(estimate, truth);
  s.optimised = layout::relative_pose_error(optimised, truth);
  s.odometry = layout::relative_pose_error(odo, truth);
  s.estimate_ate = layout::absolute_trajectory_error(estimate, truth);
  s.optimised_ate = layout::absolute_trajectory_error(optimised, truth);
  s.odometry_ate = layout::absolute_trajectory_error(odo, truth);
  s.loop_median_ms = median_ms(loop_s);
  s.mean_rms_m = rms_n > 0 ? rms_sum / static_cast<double>(rms_n) : 0.0;
  s.align_median_ms = median_ms(align_s);
  s.merge_median_ms = median_ms(merge_s);
  if (!step_s.empty()) {
    const layout::ErrorStats st = layout::error_stats(step_s);
    s.step_p95_ms = st.p95 * 1e3;
    s.step_max_ms = st.max * 1e3;
  }
  s.edges = model.region.edge_count();
  s.solid_edges = model.region.solid_edge_count();
  s.area_m2 = model.region.area_m2();
  s.small_objects = model.small_objects.objects().size();
  s.transients = model.transients.size();

  bool io_ok = true;
  if (!options.out.empty()) {
    std::ofstream out(options.out);
    if (out) layout::write_model_json(model, out);
    if (!out) {
      log << "nbvscout layout: cannot write " << options.out.string() << "\n";
      io_ok = false;
    }
  }
  if (!options.svg.empty()) {
    std::ofstream out(options.svg);
    if (out) layout::write_svg(model, out);
    if (!out) {
      log << "nbvscout layout: cannot write " << options.svg.string() << "\n";
      io_ok = false;
    }
  }
  if (!options.trajectory.empty() && !write_tum(options.trajectory, stamps, optimised)) {
    log << "nbvscout layout: cannot write " << options.trajectory.string() << "\n";
    io_ok = false;
  }
  if (!options.steps.empty() && !write_steps(options.steps, stamps, reports, estimate, truth, odo)) {
    log << "nbvscout layout: cannot write " << options.steps.string() << "\n";
    io_ok = false;
  }
  if (!options.groundtruth.empty() && !write_tum(options.groundtruth, stamps, truth)) {
    log << "nbvscout layout: cannot write " << options.groundtruth.string() << "\n";
    io_ok = false;
  }

  const layout::TerminationReport term = model.region.termination(config.layout.termination.max_free_edge_m);
  log << "nbvscout layout: " << options.carmen.filename().string() << ": " << s.scans << " scans (odometry paired by "
      << describe(odometry.used) << ", " << s.odometry_missing << " without), " << s.merged << " merged, "
      << s.unreliable << " unreliable alignments (" << (config.layout.align.merge_unreliable ? "merged" : "not merged")
      << ", flagged in the path), " << s.skipped << " skipped, " << s.truncated << " link models truncated, " << data->errors.size() << " bad lines ("
      << carmen::describe_dropped(*data) << ")\n";
  for (const auto& [reason, count] : reasons) log << "  unreliable: " << count << " x " << reason << "\n";
  log << "  parallel case: " << s.parallel_endpoints << " steps fixed by endpoints, " << s.parallel_odometry
      << " by odometry; mean alignment RMS " << s.mean_rms_m * 100.0 << " cm\n";
  log << "  per-step relative pose error against the corrected poses (" << s.estimate.translation_m.count
      << " steps):\n";
  print_rpe(log, "online", s.estimate);
  if (builder.graph_enabled()) print_rpe(log, "optimised", s.optimised);
  print_rpe(log, "odometry", s.odometry);
  log << "  absolute trajectory error (RMSE, max) against the corrected poses: online " << s.estimate_ate.rmse_m * 100.0
      << " cm, " << s.estimate_ate.translation_m.max * 100.0 << " cm";
  if (builder.graph_enabled()) {
    log << " | optimised " << s.optimised_ate.rmse_m * 100.0 << " cm, " << s.optimised_ate.translation_m.max * 100.0
        << " cm";
  }
  log << " | odometry " << s.odometry_ate.rmse_m * 100.0 << " cm, " << s.odometry_ate.translation_m.max * 100.0
      << " cm\n";
  if (builder.graph_enabled()) {
    log << "  pose graph: " << s.graph_nodes << " views, " << s.graph_edges << " edges (" << s.loop_edges
        << " loop closures, " << s.loops_gated << " gated), " << s.optimisations << " optimisations in " << s.optimise_total_s * 1e3
        << " ms; the last: solve " << s.final_optimise_s * 1e3 << " ms, re-merge " << s.final_remerge_s * 1e3
        << " ms, views moved up to " << s.final_max_shift_m * 100.0 << " cm; loop search median "
        << s.loop_median_ms << " ms per view\n  last solve: " << final_solve << "\n";
  }
  log << "  layout: " << model.region.rings.size() << " rings, " << s.edges << " edges (" << s.solid_edges
      << " solid), safe region " << s.area_m2 << " m^2 (" << shrunk_area_m2(model.region, config.layout.robot_radius_m)
      << " m^2 shrunk by the robot radius " << config.layout.robot_radius_m << " m)"
      << ", free edges over " << config.layout.termination.max_free_edge_m << " m: " << term.free_edges_over
      << (term.complete ? " (complete)" : " (not complete)") << "\n";
  log << "  small objects " << s.small_objects << ", transient objects " << s.transients << "\n";
  log << "  time per step (ms): align median " << s.align_median_ms << ", merge median " << s.merge_median_ms
      << ", align+merge p95 " << s.step_p95_ms << ", max " << s.step_max_ms << "\n";
  if (summary_out != nullptr) *summary_out = s;
  if (!io_ok) return 1;
  return (s.skipped > 0 || !data->errors.empty()) ? 3 : 0;
}

}  // namespace nbvscout::cli
