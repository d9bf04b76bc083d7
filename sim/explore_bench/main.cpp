// nbvscout-bench-explore: one exploration run of a simulated floor plan
// through the NBV process's own loop (bench_explore.hpp). Exit status: 0
// done; 1 an input cannot be used, an output cannot be written, or the
// robot collided; 2 a bad option or configuration.
#include <CLI/CLI.hpp>

#include <iostream>

#include "sim/explore_bench/bench_explore.hpp"

int main(int argc, char** argv) {
  CLI::App app{
      "explore a simulated floor plan with the NBV process's exploration session (NBV planner or a frontier\n"
      "baseline) and a simulated robot running the onboard view, path and fit code, as fast as the CPU allows;\n"
      "report views, path length, coverage and planning time"};
  nbvscout::explore_bench::BenchExploreOptions options;
  nbvscout::explore_bench::add_bench_explore_options(app, options);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;
  }
  return nbvscout::explore_bench::run_bench_explore(options, std::cerr);
}
