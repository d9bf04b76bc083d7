// nbvscout: offline inspection of the onboard pipeline (fit, layout; the
// exploration benchmark is sim/explore_bench's nbvscout-bench-explore).
// Exit status: 0 done; 1 an input cannot be read or used (a
// log, a floor plan) or an output cannot be written, or an unexpected error;
// 2 bad options or configuration, or an output that is one of the inputs;
// 3 the log had bad lines or skipped scans, or no scans at all. No input ends
// the program by an exception: the last resort is the catch below.
#include <CLI/CLI.hpp>
#include <exception>
#include <iostream>
#include <new>

#include "offboard/cli/fit_command.hpp"
#include "offboard/cli/layout_command.hpp"

namespace {

int run(int argc, char** argv) {
  CLI::App app{"nbvscout: offline inspection of the onboard pipeline"};
  app.require_subcommand(1);
  nbvscout::cli::FitOptions fit;
  CLI::App* fit_cmd = nbvscout::cli::add_fit_command(app, fit);
  nbvscout::cli::LayoutOptions layout;
  CLI::App* layout_cmd = nbvscout::cli::add_layout_command(app, layout);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;  // prints the help or the error
  }
  if (fit_cmd->parsed()) return nbvscout::cli::run_fit(fit, std::cerr);
  if (layout_cmd->parsed()) return nbvscout::cli::run_layout(layout, std::cerr);
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    return run(argc, argv);
  } catch (const std::bad_alloc&) {
    std::cerr << "nbvscout: out of memory\n";
  } catch (const std::exception& e) {
    std::cerr << "nbvscout: " << e.what() << "\n";
  }
  return 1;
}
