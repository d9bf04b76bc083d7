#include <CLI/CLI.hpp>
#include <iostream>

#include "offboard/cli/bench_explore_command.hpp"
#include "offboard/cli/fit_command.hpp"
#include "offboard/cli/layout_command.hpp"

int main(int argc, char** argv) {
  CLI::App app{"nbvscout: offline inspection of the onboard pipeline"};
  app.require_subcommand(1);
  nbvscout::cli::FitOptions fit;
  CLI::App* fit_cmd = nbvscout::cli::add_fit_command(app, fit);
  nbvscout::cli::LayoutOptions layout;
  CLI::App* layout_cmd = nbvscout::cli::add_layout_command(app, layout);
  nbvscout::cli::BenchExploreOptions bench;
  CLI::App* bench_cmd = nbvscout::cli::add_bench_explore_command(app, bench);
  CLI11_PARSE(app, argc, argv);
  if (fit_cmd->parsed()) return nbvscout::cli::run_fit(fit, std::cerr);
  if (layout_cmd->parsed()) return nbvscout::cli::run_layout(layout, std::cerr);
  if (bench_cmd->parsed()) return nbvscout::cli::run_bench_explore(bench, std::cerr);
  return 2;
}
