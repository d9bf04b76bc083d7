// NbvProcess: the offboard NBV process, nbvscout-nbv. It serves the radio
// link (link::LinkServer with deferred model acks, offboard_link/
// driver's LinkServerDriver), journals every received LocalModel and the session's
// records (journal::Journal, durable before each append returns) and only
// then acks the model (commit_models), feeds the ExplorationSession and
// sends its commands, serves the navigation monitor (monitor::MonitorHub
// and MonitorServer, their own threads), and at the end writes the layout
// (JSON, SVG) and a report into the output directory. After each 360 deg
// view it writes the layout so far (views/view-NNN.json): the process knows
// no floor plan, so the coverage figure is computed outside production from
// these files (sim/eval, nbvscout-eval).
//
// Start-up replays the journal: each journaled model is merged again at
// its journaled estimate, the session's records restore its views, goals
// and failures, a model journaled without its session record is processed
// again, and the LinkServer's duplicate detection is seeded with the last
// journaled model (restore()), so the robot's resends are not merged twice.
// Each connection hands the session the robot's boot id (the Hello's); a
// new boot taking the link over without a gap is a disconnect and a
// connect, so the session relocalises the robot (see ExplorationSession).
// SIGINT / SIGTERM (hal/os/SignalFd): kStop is sent first and flushed, the
// outputs written, and the process exits.
//
// Offboard code: it allocates and blocks in poll() for at most
// output.loop_period_s. Memory: the layout model and planner indexes, the
// link server's buffers, the replayed journal while starting. Each loop
// pass: O(bytes received) plus one session step per event.
#pragma once

#include <chrono>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "hal/os/signal_fd.hpp"
#include "offboard/explorer/exploration_session.hpp"
#include "offboard/explorer/link_model_adapter.hpp"
#include "offboard/journal/journal.hpp"
#include "offboard/monitor/monitor_hub.hpp"
#include "offboard/monitor/monitor_server.hpp"
#include "offboard/nbv_app/offboard_config.hpp"
#include "offboard_link/driver/link_server_driver.hpp"
#include "offboard_link/link_server.hpp"

namespace nbvscout::nbv_app {

struct NbvOptions {
  std::filesystem::path config;
  std::filesystem::path journal;  // empty: the config's
  std::filesystem::path out;      // empty: the config's
  std::optional<std::uint32_t> max_views;
  std::optional<std::uint16_t> monitor_port;
  std::optional<std::uint16_t> link_port;  // 0: any free port
  bool no_monitor = false;
};

class NbvProcess {
 public:
  NbvProcess();
  ~NbvProcess();
  NbvProcess(const NbvProcess&) = delete;
  NbvProcess& operator=(const NbvProcess&) = delete;

  // Loads the configuration, replays the journal, opens the
  // signalfd, binds the link and the monitor. Exit status on failure.
  [[nodiscard]] std::optional<int> setup(const NbvOptions& options);
  // Runs to the end of the exploration or a signal; the exit status.
  [[nodiscard]] int run();

 private:
  using Clock = std::chrono::steady_clock;

  [[nodiscard]] double now() const;
  [[nodiscard]] bool replay(std::string& error);
  [[nodiscard]] bool take_model(const link::LocalModel& received, double t);
  void handle(explorer::Output& out, bool journal_records);
  [[nodiscard]] bool journal_session(const explorer::SessionRecord& r);
  void publish();
  void progress(const explorer::ViewDone& v);
  void flush_link(double seconds);
  [[nodiscard]] bool write_outputs(const std::string& ended);

  OffboardConfig config_;
  hal::os::SignalFd signals_;
  std::filesystem::path out_dir_;
  std::filesystem::path journal_path_;
  std::unique_ptr<explorer::ExplorationSession> session_;
  std::unique_ptr<explorer::LinkModelAdapter> adapter_;
  std::unique_ptr<link::LinkServer> server_;
  std::unique_ptr<link::LinkServerDriver> driver_;
  std::optional<journal::Journal> journal_;
  std::unique_ptr<monitor::MonitorHub> hub_;
  std::unique_ptr<monitor::MonitorServer> monitor_;
  Clock::time_point t0_;
  double last_publish_ = -1.0;
  bool connected_ = false;
  bool protective_stop_ = false;         // the robot's last Status reported its protective stop
  std::uint64_t protective_stops_ = 0;   // ... and this many engagements
  std::uint64_t connected_boot_ = 0;  // the robot boot of the connection the session was told of
  bool journal_failed_ = false;
  std::vector<core::Vec2> trail_;
  std::string last_message_;
  layout::LocalModel local_;

  std::uint64_t models_received_ = 0;
  std::uint64_t models_replayed_ = 0;
  std::uint64_t session_replayed_ = 0;
  std::uint64_t models_reprocessed_ = 0;
  std::uint64_t models_bad_ = 0;
  std::uint64_t max_acked_seen_ = 0;  // the robot's kModelsAcked counter, highest seen
  std::uint32_t last_model_seq_ = 0;
  std::uint64_t last_boot_id_ = 0;
  std::vector<std::uint32_t> journaled_seqs_;
};

}  // namespace nbvscout::nbv_app
