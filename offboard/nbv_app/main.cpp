// nbvscout-nbv: the offboard NBV process (NbvProcess): serves the robot's
// link, explores with the NBV planner, journals, serves the monitor, writes
// the layout and the report.
#include <CLI/CLI.hpp>
#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>

#include "offboard/nbv_app/nbv_process.hpp"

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
  CLI11_PARSE(app, argc, argv);
  if (max_views > 0) o.max_views = max_views;
  if (monitor_port >= 0) o.monitor_port = static_cast<std::uint16_t>(monitor_port);
  if (link_port >= 0) o.link_port = static_cast<std::uint16_t>(link_port);
  spdlog::set_default_logger(spdlog::stderr_color_mt("nbvscout-nbv"));  // stdout carries the progress lines
  spdlog::set_pattern("%H:%M:%S.%e nbvscout-nbv %l: %v");
  nbvscout::nbv_app::NbvProcess process;
  if (const std::optional<int> failed = process.setup(o)) return *failed;
  return process.run();
}
