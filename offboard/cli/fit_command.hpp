// `nbvscout fit`: every scan of a CARMEN log through the onboard fitter,
// written as one JSON object per scan, with the run's figures printed.
#pragma once

#include <CLI/CLI.hpp>
#include <filesystem>
#include <iosfwd>
#include <string>

#include "onboard/fit/fit_params.hpp"
#include "offboard/carmen/carmen_log.hpp"

namespace nbvscout::cli {

struct FitOptions {
  std::filesystem::path carmen;
  std::filesystem::path out;
  fit::FitParams params;
  carmen::BearingConvention convention = carmen::BearingConvention::kStartAtMinus90;
  double max_range_m = carmen::kDefaultMaxValidRange;
};

// Registers the subcommand; `options` must outlive the parse.
CLI::App* add_fit_command(CLI::App& app, FitOptions& options);

// Runs it. Returns the process exit code; messages go to `log`.
[[nodiscard]] int run_fit(const FitOptions& options, std::ostream& log);

}  // namespace nbvscout::cli
