// nbvscout-nbv: the offboard NBV process (NbvProcess): serves the robot's
// link, explores with the NBV planner, journals, serves the monitor, writes
// the layout and the report. --print-config loads and validates the
// configuration as a run would (with the command line's overrides), prints
// every effective value (key = value unit   (file)   # doc) and exits 0
// without opening a socket, the journal or the output directory.
#include <CLI/CLI.hpp>
#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>

#include <cstdio>
#include <iostream>

#include "offboard/nbv_app/nbv_process.hpp"

namespace {

// The configuration with the command line's overrides, each attributed to its flag.
int print_config(const nbvscout::nbv_app::NbvOptions& o) {
  std::string error;
  std::optional<nbvscout::nbv_app::OffboardConfig> c = nbvscout::nbv_app::load_offboard_config(o.config, error);
  if (!c) {
    std::fprintf(stderr, "nbvscout-nbv: %s\n", error.c_str());
    return 2;
  }
  const auto from_flag = [&](const char* key, const char* flag) { c->origins[key] = flag; };
  if (o.max_views) {
    c->explorer.max_views = *o.max_views;
    from_flag("planner.exploration.max_views", "--max-views");
  }
  if (o.monitor_port) {
    c->monitor.port = *o.monitor_port;
    from_flag("monitor.port", "--monitor-port");
  }
  if (o.link_port) {
    c->link.server_port = *o.link_port;
    from_flag("link.link.server_port", "--link-port");
  }
  if (!o.journal.empty()) {
    c->journal_path = o.journal;
    from_flag("journal.path", "--journal");
  }
  if (!o.out.empty()) {
    c->output_dir = o.out;
    from_flag("output.dir", "--out");
  }
  if (const std::string_view e = nbvscout::explorer::validate(c->explorer); !e.empty()) {
    std::fprintf(stderr, "nbvscout-nbv: %.*s\n", static_cast<int>(e.size()), e.data());
    return 2;
  }
  nbvscout::nbv_app::print_offboard_config(std::cout, *c);
  return std::cout.flush() ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"nbvscout-nbv: the offboard next-best-view process"};
  nbvscout::nbv_app::NbvOptions o;
  std::uint32_t max_views = 0;
  int monitor_port = -1;
  int link_port = -1;
  app.add_option("--config", o.config, "config/offboard.yaml")->required()->check(CLI::ExistingFile);
  app.add_option("--journal", o.journal, "journal file (overrides journal.path)");
  app.add_option("--out", o.out, "output directory (overrides output.dir)");
  app.add_option("--max-views", max_views, "stop after this many 360 deg views");
  app.add_option("--monitor-port", monitor_port, "monitor TCP port (overrides monitor.port; 0: any free port)")
      ->check(CLI::Range(0, 65535));
  app.add_option("--link-port", link_port, "link TCP port (overrides link.server_port; 0: any free port)")
      ->check(CLI::Range(0, 65535));
  app.add_flag("--no-monitor", o.no_monitor, "do not serve the web monitor");
  bool print = false;
  app.add_flag("--print-config", print, "print every effective value with its unit and file, then exit");
  CLI11_PARSE(app, argc, argv);
  if (max_views > 0) o.max_views = max_views;
  if (monitor_port >= 0) o.monitor_port = static_cast<std::uint16_t>(monitor_port);
  if (link_port >= 0) o.link_port = static_cast<std::uint16_t>(link_port);
  if (print) return print_config(o);
  spdlog::set_default_logger(spdlog::stderr_color_mt("nbvscout-nbv"));  // stdout carries the progress lines
  spdlog::set_pattern("%H:%M:%S.%e nbvscout-nbv %l: %v");
  nbvscout::nbv_app::NbvProcess process;
  if (const std::optional<int> failed = process.setup(o)) return *failed;
  return process.run();
}
