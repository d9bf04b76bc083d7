// `nbvscout layout`: the layout of a building from a CARMEN log's scans, with
// the log's raw ODOM lines as the odometry prior. Each scan takes the
// production input path: the onboard fitter, the link model the robot would
// send (onboard/fit_link, through the wire codec), the NBV process's
// LinkModelAdapter (polylines cast at 0.5 deg to rebuild the local model),
// then alignment with the layout and merging at the estimate composed with
// the odometry increment, as ExplorationSession merges. Writes the model (JSON), its drawing (SVG) and the estimated pose
// of every scan (TUM: timestamp x y z qx qy qz qw, z = 0), and prints the
// per-step relative pose error against the log's corrected poses next to
// the same figures for raw odometry. The corrected poses are used for those
// figures (and --groundtruth) only, never by the layout.
//
// Memory: the whole log, the model and one record per scan. Complexity: one
// fit, one link model, one cast local model, one alignment and one merge per scan.
#pragma once

#include <CLI/CLI.hpp>
#include <cstddef>
#include <filesystem>
#include <iosfwd>
#include <optional>
#include <string>

#include "offboard/cli/carmen_odometry.hpp"
#include "offboard/layout/relative_pose_error.hpp"
#include "offboard/carmen/carmen_log.hpp"

namespace nbvscout::cli {

struct LayoutOptions {
  std::filesystem::path carmen;
  std::filesystem::path out;         // model JSON (optional)
  std::filesystem::path svg;         // drawing (optional)
  std::filesystem::path trajectory;  // TUM estimate (optional)
  std::filesystem::path groundtruth; // TUM corrected poses (optional)
  std::filesystem::path config;      // YAML (optional: built-in defaults = config/layout.yaml)
  std::filesystem::path steps;       // per-step CSV (optional)
  carmen::BearingConvention convention = carmen::BearingConvention::kStartAtMinus90;
  OdometryPairing pairing = OdometryPairing::kAuto;
  double max_range_m = carmen::kDefaultMaxValidRange;
  std::size_t first = 0;  // first scan used
  std::size_t limit = 0;  // scans used (0: all)
  // A closed loop is optimised once this many scans were merged since the
  // last optimisation (and always at the end): a log's scans come every
  // metre or so, a robot's views every few metres.
  std::size_t optimise_every = 10;
  bool verbose = false;   // one line per unreliable step
  bool print_config = false;
};

// What a run measured (also what the data tests check).
struct LayoutSummary {
  std::size_t scans = 0;
  std::size_t merged = 0;
  std::size_t unreliable = 0;
  std::size_t parallel_endpoints = 0;
  std::size_t parallel_odometry = 0;
  std::size_t skipped = 0;         // records the fitter cannot take
  std::size_t truncated = 0;       // scans whose polylines did not all fit the link model
  std::size_t odometry_missing = 0;
  layout::RelativePoseError estimate;   // each scan's pose as estimated when it came (online)
  layout::RelativePoseError optimised;  // the final poses, after the last graph optimisation
  layout::RelativePoseError odometry;
  layout::AbsoluteTrajectoryError estimate_ate;
  layout::AbsoluteTrajectoryError optimised_ate;
  layout::AbsoluteTrajectoryError odometry_ate;
  std::size_t graph_nodes = 0;
  std::size_t graph_edges = 0;
  std::size_t loop_edges = 0;
  std::size_t loops_gated = 0;  // loop alignments that disagreed with the graph, left out
  std::size_t optimisations = 0;
  double optimise_total_s = 0.0;   // every solve of the run
  double final_optimise_s = 0.0;   // the last one's solve ...
  double final_remerge_s = 0.0;    // ... and its re-merge
  double final_max_shift_m = 0.0;  // how far it moved the views
  double loop_median_ms = 0.0;     // the loop-closure search per merged view
  double mean_rms_m = 0.0;         // mean alignment residual of reliable steps
  double align_median_ms = 0.0;
  double merge_median_ms = 0.0;
  double step_p95_ms = 0.0;        // align + merge
  double step_max_ms = 0.0;
  std::size_t edges = 0;
  std::size_t solid_edges = 0;
  double area_m2 = 0.0;
  std::size_t small_objects = 0;
  std::size_t transients = 0;
};

CLI::App* add_layout_command(CLI::App& app, LayoutOptions& options);

// Runs it; the process exit code. Messages go to `log`.
[[nodiscard]] int run_layout(const LayoutOptions& options, std::ostream& log,
                             LayoutSummary* summary = nullptr);

}  // namespace nbvscout::cli
