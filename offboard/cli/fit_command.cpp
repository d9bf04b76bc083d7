#include "offboard/cli/fit_command.hpp"

#include <algorithm>
#include <chrono>
#include <fstream>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <ostream>
#include <vector>

#include "offboard/cli/same_file_guard.hpp"
#include "onboard/fit/scan_fitter.hpp"

namespace nbvscout::cli {

namespace {

nlohmann::json scan_json(std::size_t index, const core::Scan& scan, const fit::FitResult& result) {
  nlohmann::json points = nlohmann::json::array();
  for (std::size_t i = 0; i < scan.count; ++i) {
    if (!scan.valid(i)) {
      points.push_back(nullptr);
      continue;
    }
    const double b = scan.bearing(i);
    points.push_back({scan.range[i] * std::cos(b), scan.range[i] * std::sin(b)});
  }
  nlohmann::json polylines = nlohmann::json::array();
  for (const fit::Polyline& p : result.polylines) {
    nlohmann::json vertices = nlohmann::json::array();
    for (const core::Point2f& v : result.vertices_of(p)) vertices.push_back({v.x, v.y});
    polylines.push_back({{"first", p.first_beam}, {"last", p.last_beam}, {"vertices", std::move(vertices)}});
  }
  nlohmann::json discarded(std::vector<std::uint16_t>(result.discarded.begin(), result.discarded.end()));
  return {{"scan", index}, {"points", std::move(points)}, {"polylines", std::move(polylines)},
          {"discarded", std::move(discarded)}};
}

}  // namespace

CLI::App* add_fit_command(CLI::App& app, FitOptions& options) {
  CLI::App* cmd = app.add_subcommand(
      "fit",
      "Fit polylines to every scan of a CARMEN log, as the robot does onboard.\n"
      "Bearings (REP-103, x forward, y left, counter-clockwise): a log with n = 181 or\n"
      "361 beams has beam i at -90 deg + i * 180 deg / (n - 1). For n = 180 or 360 the\n"
      "CARMEN tools differ by half a step: by default beam i is at -90 deg + i * 180 deg / n\n"
      "(--bearing start); --bearing centred puts it at -90 deg + (i + 0.5) * 180 deg / n.");
  cmd->add_option("--carmen", options.carmen, "CARMEN log, plain or .gz")->required()->check(CLI::ExistingFile);
  cmd->add_option("--out", options.out, "output, one JSON object per scan (JSON lines)")->required();
  cmd->add_option("--epsilon", options.params.epsilon_m, "fit error bound, metres")
      ->capture_default_str()
      ->check(CLI::Range(1e-4, 1.0));
  cmd->add_option("--max-range", options.max_range_m, "readings at or beyond this are no return, metres")
      ->capture_default_str()
      ->check(CLI::Range(0.1, 1000.0));
  cmd->add_option("--min-cluster", options.params.min_cluster_points,
                  "clusters with fewer points are discarded")
      ->capture_default_str()
      ->check(CLI::Range(2, 400));
  const std::map<std::string, carmen::BearingConvention> conventions{
      {"start", carmen::BearingConvention::kStartAtMinus90}, {"centred", carmen::BearingConvention::kCentred}};
  // IsMember (a transform, so it runs first) checks and names the words; the
  // transformer then maps them to the enum (its own description and errors
  // would print the enum's bytes).
  cmd->add_option("--bearing", options.convention, "bearing convention for 180/360-beam logs")
      ->transform(CLI::CheckedTransformer(conventions, CLI::ignore_case).description(""))
      ->transform(CLI::IsMember(std::vector<std::string>{"start", "centred"}, CLI::ignore_case))
      ->type_name("TEXT")
      ->default_str("start");
  return cmd;
}

int run_fit(const FitOptions& options, std::ostream& log) {
  if (const fit::ParamError e = fit::validate(options.params); e != fit::ParamError::kOk) {
    log << "nbvscout fit: " << fit::describe(e) << "\n";
    return 2;
  }
  if (const std::string e = output_overwrites_input({{"--carmen", options.carmen}}, {{"--out", options.out}});
      !e.empty()) {
    log << "nbvscout fit: " << e << "\n";
    return 2;
  }
  std::string error;
  const std::optional<carmen::Log> data = carmen::read_log(options.carmen, error);
  if (!data) {
    log << "nbvscout fit: " << error << "\n";
    return 1;
  }
  for (const carmen::ParseError& e : data->errors) {
    log << options.carmen.string() << ":" << e.line << ": " << e.message << "\n";
  }
  if (data->scans.empty()) {
    log << "nbvscout fit: " << carmen::describe_no_scans(*data, options.carmen) << "\n";
    return 3;
  }
  std::ofstream out(options.out);
  if (!out) {
    log << "nbvscout fit: cannot write " << options.out.string() << "\n";
    return 1;
  }
  auto fitter = std::make_unique<fit::ScanFitter>(options.params);
  auto result = std::make_unique<fit::FitResult>();
  auto scan = std::make_unique<core::Scan>();
  std::vector<double> micros;
  std::size_t valid = 0;
  std::size_t discarded = 0;
  std::size_t vertices = 0;
  std::size_t polylines = 0;
  std::size_t skipped = 0;
  for (std::size_t i = 0; i < data->scans.size(); ++i) {
    const carmen::LaserRecord& rec = data->scans[i];
    if (!carmen::to_scan(rec, options.convention, options.max_range_m, *scan)) {
      log << options.carmen.string() << ":" << rec.line << ": scan has " << rec.ranges.size()
          << " beams; the fitter takes 2.." << core::Scan::capacity() << "\n";
      ++skipped;
      continue;
    }
    const auto t0 = std::chrono::steady_clock::now();
    fitter->fit(*scan, *result);
    const auto t1 = std::chrono::steady_clock::now();
    micros.push_back(std::chrono::duration<double, std::micro>(t1 - t0).count());
    valid += result->valid_beams;
    discarded += result->discarded.size();
    vertices += result->vertices.size();
    polylines += result->polylines.size();
    out << scan_json(i, *scan, *result).dump() << "\n";
  }
  out.flush();
  if (!out) {
    log << "nbvscout fit: write to " << options.out.string() << " failed\n";
    return 1;
  }
  const std::size_t n = micros.size();
  const auto per_scan = [n](std::size_t total) { return static_cast<double>(total) / static_cast<double>(n); };
  std::sort(micros.begin(), micros.end());
  log << "nbvscout fit: " << n << " scans fitted, " << skipped << " skipped, " << data->errors.size()
      << " bad lines (" << carmen::describe_dropped(*data) << ")\n";
  if (n > 0) {
    log << "  vertices/scan " << per_scan(vertices) << ", polylines/scan " << per_scan(polylines)
        << ", discarded "
        << 100.0 * static_cast<double>(discarded) / static_cast<double>(std::max<std::size_t>(valid, 1))
        << "% of valid beams\n"
        << "  fit time/scan (us, single timed pass): median " << micros[n / 2] << ", max " << micros.back()
        << "\n";
  }
  return (skipped > 0 || !data->errors.empty()) ? 3 : 0;
}

}  // namespace nbvscout::cli
