#include "offboard/nbv_app/nbv_process.hpp"

#include <spdlog/spdlog.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <numbers>

#include "hal/net/socket_address.hpp"
#include "offboard/explorer/model_record.hpp"
#include "offboard/explorer/session_record.hpp"
#include "offboard/layout/model_json.hpp"
#include "offboard/layout/model_svg.hpp"
#include "offboard_link/driver/key_file.hpp"
#include "offboard_link/driver/link_server_driver.hpp"

namespace nbvscout::nbv_app {

namespace {

namespace fs = std::filesystem;
using explorer::SessionRecord;
using explorer::SessionRecordKind;

explorer::Request to_request(const monitor::UserRequest& u) {
  explorer::Request r;
  r.id = u.id;
  r.goal = u.goal;
  r.on = u.on;
  switch (u.kind) {
    case monitor::RequestKind::kPlanNext:
      r.kind = explorer::RequestKind::kPlanNext;
      break;
    case monitor::RequestKind::kGoTo:
      r.kind = explorer::RequestKind::kGoTo;
      break;
    case monitor::RequestKind::kPause:
      r.kind = explorer::RequestKind::kPause;
      break;
    case monitor::RequestKind::kResume:
      r.kind = explorer::RequestKind::kResume;
      break;
    case monitor::RequestKind::kContinuous:
      r.kind = explorer::RequestKind::kContinuous;
      break;
  }
  return r;
}

core::Pose2 to_layout(const core::Pose2& p) { return {p.x, p.y, p.theta}; }

}  // namespace

NbvProcess::NbvProcess() = default;
NbvProcess::~NbvProcess() {
  if (monitor_) monitor_->stop();
}

double NbvProcess::now() const { return std::chrono::duration<double>(Clock::now() - t0_).count(); }

std::optional<int> NbvProcess::setup(const NbvOptions& o) {
  t0_ = Clock::now();
  std::string error;
  std::optional<OffboardConfig> c = load_offboard_config(o.config, error);
  if (!c) {
    spdlog::error("{}", error);
    return 2;
  }
  config_ = *c;
  if (o.max_views) config_.explorer.max_views = *o.max_views;
  if (o.monitor_port) config_.monitor.port = *o.monitor_port;
  if (const std::string_view e = explorer::validate(config_.explorer); !e.empty()) {
    spdlog::error("{}", e);
    return 2;
  }
  journal_path_ = o.journal.empty() ? config_.journal_path : o.journal;
  out_dir_ = o.out.empty() ? config_.output_dir : o.out;

  session_ = std::make_unique<explorer::ExplorationSession>(config_.explorer, config_.layout.layout, config_.planner);
  adapter_ = std::make_unique<explorer::LinkModelAdapter>(config_.layout.layout.local, config_.explorer.beam_increment_rad);
  link::LinkKey key;
  std::string message;
  if (link::load_key_file(config_.link.key_file, key, message) != link::KeyFileError::kOk) {
    spdlog::error("{}", message);
    return 2;
  }
  link::LinkServerConfig sc = config_.link.server;
  sc.defer_model_acks = true;
  std::uint64_t boot = 0;
  {
    std::FILE* f = std::fopen("/dev/urandom", "rb");
    if (f == nullptr || std::fread(&boot, sizeof boot, 1, f) != 1) boot = static_cast<std::uint64_t>(t0_.time_since_epoch().count());
    if (f != nullptr) std::fclose(f);
  }
  server_ = std::make_unique<link::LinkServer>(key, sc, boot);
  if (!replay(error)) {
    spdlog::error("{}", error);  // names the journal's path once
    return 1;
  }
  if (signals_.open({SIGINT, SIGTERM}) != hal::os::SignalFd::Status::kOk) {
    spdlog::error("cannot open a signalfd: {}", std::strerror(signals_.last_error()));
    return 1;
  }
  const std::uint16_t port = o.link_port ? *o.link_port : config_.link.server_port;
  const std::optional<hal::net::SocketAddress> address = hal::net::SocketAddress::parse(config_.link.listen_host, port);
  if (!address) {
    spdlog::error("link.listen_host '{}' is not a numeric address", config_.link.listen_host);
    return 2;
  }
  driver_ = std::make_unique<link::LinkServerDriver>(*server_);
  if (driver_->listen(*address) != hal::net::NetStatus::kOk) {
    spdlog::error("cannot listen on {}:{}: {}", config_.link.listen_host, port, std::strerror(driver_->last_error()));
    return 1;
  }
  std::printf("nbvscout-nbv: link listening on %s:%u\n", config_.link.listen_host.c_str(), driver_->port());
  hub_ = std::make_unique<monitor::MonitorHub>(config_.monitor.max_pending_requests);
  if (!o.no_monitor) {
    monitor_ = std::make_unique<monitor::MonitorServer>(*hub_, config_.monitor);
    if (!monitor_->start(error)) {
      spdlog::error("monitor: {}", error);
      return 1;
    }
    std::printf("nbvscout-nbv: monitor at %s\n", monitor_->url().c_str());
    for (const std::string& w : monitor_->warnings()) spdlog::warn("monitor: {}", w);
  }
  std::fflush(stdout);
  return std::nullopt;
}

bool NbvProcess::replay(std::string& error) {
  std::vector<journal::Record> records;
  journal::ReplayReport report;
  journal_ = journal::Journal::open(journal_path_, records, report, error);  // its errors name the path
  if (!journal_) return false;
  if (!report.tail_error.empty()) {
    spdlog::warn("journal: dropped a torn tail of {} bytes ({})", report.dropped_tail_bytes, report.tail_error);
  }
  // The models since the last session record that is not a kModel or a
  // kPath one: a kModel record takes its model from here (a relocalisation
  // view's records follow its fourth model); any other record but kPath
  // (which a Status makes, not a model) means the session had handled
  // every model before it; what is left at the end was journaled (maybe
  // acked) but never handled.
  struct Pending {
    std::uint64_t boot = 0;
    std::unique_ptr<link::LocalModel> model;
    layout::LocalModel local;
  };
  std::vector<Pending> pending;
  const auto event = [](const Pending& p) {
    return explorer::ModelEvent{p.model->model_seq, p.model->view_stop, to_layout(p.model->odometry), &p.local, p.boot};
  };
  for (const journal::Record& r : records) {
    if (r.type == journal::RecordType::kLocalModel) {
      Pending p;
      p.model = std::make_unique<link::LocalModel>();
      if (!explorer::decode_model_record(r.payload, p.boot, *p.model, error)) {
        error = "journal " + journal_path_.string() + ": " + error;
        return false;
      }
      ++models_replayed_;
      last_model_seq_ = p.model->model_seq;
      last_boot_id_ = p.boot;
      journaled_seqs_.push_back(p.model->model_seq);
      if (!adapter_->convert(*p.model, p.local)) p.local = layout::LocalModel{};
      pending.push_back(std::move(p));
      continue;
    }
    const std::optional<SessionRecord> s = explorer::decode_session_record(r.payload, error);
    if (!s) {
      error = "journal " + journal_path_.string() + ": " + error;
      return false;
    }
    ++session_replayed_;
    if (s->kind == SessionRecordKind::kModel) {
      const auto it = std::find_if(pending.begin(), pending.end(),
                                   [&](const Pending& p) { return p.model->model_seq == s->model_seq; });
      if (it == pending.end()) {
        error = "journal " + journal_path_.string() + ": session record for model " + std::to_string(s->model_seq) +
                " without its model";
        return false;
      }
      session_->replay_model(event(*it), *s);
      pending.erase(it);
    } else {
      session_->replay_record(*s);
      if (s->kind != SessionRecordKind::kPath) pending.clear();
    }
  }
  for (const Pending& p : pending) {
    if (p.model->view_stop == 0) continue;
    // Journaled (and maybe acked) but never processed: process it now.
    explorer::Output out;
    session_->on_model(0.0, event(p), out);
    ++models_reprocessed_;
    handle(out, true);
  }
  if (models_replayed_ > 0) {
    server_->restore(last_boot_id_, last_model_seq_);
    spdlog::info("journal: replayed {} models and {} session records ({} views, last model {}), {} re-processed",
                 models_replayed_, session_replayed_, session_->views(), last_model_seq_, models_reprocessed_);
  }
  return true;
}

bool NbvProcess::journal_session(const SessionRecord& r) {
  if (journal_failed_) return false;
  const std::vector<std::uint8_t> bytes = explorer::encode_session_record(r);
  std::string error;
  if (!journal_->append(journal::RecordType::kSession, bytes, error)) {
    spdlog::error("{}", error);
    journal_failed_ = true;
    return false;
  }
  return true;
}

bool NbvProcess::take_model(const link::LocalModel& received, double t) {
  ++models_received_;
  const std::uint64_t boot = server_->robot_boot_id();
  std::vector<std::uint8_t> bytes;
  std::string error;
  auto model = std::make_unique<link::LocalModel>();
  std::uint64_t boot_back = 0;
  if (!explorer::encode_model_record(boot, received, bytes, error) ||
      !explorer::decode_model_record(bytes, boot_back, *model, error)) {
    ++models_bad_;
    spdlog::warn("model {}: {} (left out)", received.model_seq, error);
    server_->commit_models(received.model_seq);
    return true;
  }
  if (journal_failed_ || !journal_->append(journal::RecordType::kLocalModel, bytes, error)) {
    if (!journal_failed_) spdlog::error("{}; models are no longer acked", error);
    journal_failed_ = true;
    return false;
  }
  journaled_seqs_.push_back(model->model_seq);
  last_model_seq_ = model->model_seq;
  explorer::Output out;
  if (model->view_stop != 0) {
    if (!adapter_->convert(*model, local_)) {
      ++models_bad_;
      spdlog::warn("model {}: its sensing model is not usable (left out)", model->model_seq);
      server_->commit_models(model->model_seq);
      return true;
    }
  } else if (!adapter_->convert(*model, local_)) {
    local_ = layout::LocalModel{};
  }
  session_->on_model(
      t, explorer::ModelEvent{model->model_seq, model->view_stop, to_layout(model->odometry), &local_, boot}, out);
  // The session's records for this model go to the journal (one group
  // commit) before the ack and before any command they lead to.
  std::vector<journal::Record> group;
  for (const SessionRecord& r : out.records) group.push_back({journal::RecordType::kSession, explorer::encode_session_record(r)});
  if (!group.empty() && !journal_->append_all(group, error)) {
    spdlog::error("{}; models are no longer acked", error);
    journal_failed_ = true;
    return false;
  }
  out.records.clear();
  server_->commit_models(model->model_seq);
  handle(out, true);
  return true;
}

void NbvProcess::handle(explorer::Output& out, bool journal_records) {
  for (const SessionRecord& r : out.records) {
    if (journal_records) static_cast<void>(journal_session(r));
    if (r.kind == SessionRecordKind::kGoalFailed) {
      spdlog::warn("goal ({:.2f}, {:.2f}) given up: {}", r.point.x, r.point.y, r.reason);
    } else if (r.kind == SessionRecordKind::kComplete) {
      spdlog::info("exploration ended: {}", r.reason);
    }
  }
  for (link::Command& c : out.commands) {
    if (!server_->send_command(c)) spdlog::debug("no robot connected: {} not sent", link::describe(c.kind));
  }
  for (const explorer::Answer& a : out.answers) {
    static_cast<void>(hub_->answer(a.id, a.accepted, a.message));
    spdlog::info("request {}: {} ({})", a.id, a.accepted ? "accepted" : "refused", a.message);
  }
  for (const explorer::ViewDone& v : out.views_done) progress(v);
  out.clear();
}

void NbvProcess::progress(const explorer::ViewDone& v) {
  std::error_code ec;
  fs::create_directories(out_dir_ / "views", ec);
  char name[32];
  std::snprintf(name, sizeof name, "view-%03u.json", v.views);
  const fs::path snapshot = out_dir_ / "views" / name;
  std::ofstream f(snapshot);
  layout::write_model_json(session_->model(), f);
  f.close();
  if (!f) spdlog::error("cannot write {}", snapshot.string());
  std::printf("nbvscout-nbv: view %u path_m %.2f free_edges_left %zu longest_free_edge_m %.2f layout %s\n", v.views,
              v.path_m, v.free_edges_over, v.longest_free_edge_m, snapshot.string().c_str());
  std::fflush(stdout);
}

void NbvProcess::publish() {
  monitor::MonitorView v;
  v.robot = session_->robot_pose();
  v.trail = trail_;
  v.sensing_positions = session_->visited();
  v.planned_path = session_->path();
  if (!v.planned_path.empty()) v.planned_path.insert(v.planned_path.begin(), v.robot.translation());
  v.goal = session_->goal();
  for (const nbv::ScoredCandidate& c : session_->candidates()) v.candidates.push_back({c.q.x, c.q.y, c.gain_m2, c.goodness});
  v.views = session_->views();
  v.path_m = session_->path_m();
  const layout::TerminationReport term = session_->model().region.termination(config_.planner.max_free_edge_m);
  v.free_edges_left = term.free_edges_over;
  v.longest_free_edge_m = term.longest_free_edge_m;
  for (const nbv::ClosedEdge& c : session_->closed_edges()) v.closed_edges.push_back({c.a, c.b, nbv::describe(c.reason)});
  const layout::ViewGraph& graph = session_->graph();
  for (const posegraph::Edge& e : graph.edges()) {
    if (e.kind != posegraph::EdgeKind::kLoop) continue;
    v.loop_closures.push_back({graph.poses()[e.from].translation(), graph.poses()[e.to].translation()});
  }
  v.optimisations = session_->optimisations();
  v.graph_shift_m = session_->last_optimisation().max_shift_m;
  v.phase = explorer::describe(session_->phase());
  v.paused = session_->paused();
  v.continuous = session_->continuous();
  v.robot_connected = server_->robot_connected();
  v.protective_stop = protective_stop_;
  v.protective_stops = protective_stops_;
  v.message = session_->message();
  if (session_->continuous() && !session_->stream_model().segments.empty()) {
    const core::Pose2& p = session_->stream_pose();
    for (const layout::LocalSegment& s : session_->stream_model().segments) v.scan.push_back({p.apply(s.a), p.apply(s.b)});
  }
  hub_->publish(session_->model(), v);
}

void NbvProcess::flush_link(double seconds) {
  const Clock::time_point end = Clock::now() + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(seconds));
  while (Clock::now() < end) {
    driver_->run_once(std::chrono::milliseconds(10), link::LinkClock::now());
    while (server_->pop_command_ack()) {
    }
    // Models still in flight (a scan streamed as the run ended) are journaled and acked too.
    while (const std::optional<link::LocalModel> m = server_->pop_model()) {
      if (!take_model(*m, now())) return;
    }
  }
}

int NbvProcess::run() {
  const auto period = std::chrono::milliseconds(static_cast<int>(config_.loop_period_s * 1e3 + 0.5));
  std::string ended;
  int status = 0;
  explorer::Output out;
  std::string refused;  // the last refusal logged: repeats of it are not logged again
  while (ended.empty()) {
    driver_->run_once(period, link::LinkClock::now());
    for (const link::LinkServer::SessionEvent& e : server_->take_session_events()) {
      if (e.authenticated) spdlog::info("link: robot authenticated (connection {}, boot {:016x})", e.id, e.robot_boot_id);
      if (!e.authenticated && e.reason != refused) spdlog::warn("link: refused a robot (connection {}): {}", e.id, e.reason);
      refused = e.authenticated ? std::string() : e.reason;
    }
    const double t = now();
    int sig = 0;
    if (signals_.read(sig) == hal::os::SignalFd::Status::kOk && sig != 0) {
      spdlog::info("signal {}: stopping the robot", sig);
      session_->stop(out);
      handle(out, true);
      ended = "signal";
      break;
    }
    // A new robot boot may take the link over without a gap (the new
    // session replaces the old one): that is a disconnect and a connect.
    const bool connected = server_->robot_connected();
    const std::uint64_t boot = server_->active_robot_boot_id();
    if (connected_ && (!connected || boot != connected_boot_)) {
      connected_ = false;
      spdlog::info("robot disconnected");
      session_->on_disconnected(t, out);
      handle(out, true);
    }
    if (connected && !connected_) {
      connected_ = true;
      connected_boot_ = boot;
      const bool new_boot = session_->robot_boot_id() != 0 && boot != session_->robot_boot_id();
      spdlog::info("robot connected (boot {:016x}{})", boot, new_boot ? ": a new boot, its odometry restarted" : "");
      session_->on_connected(t, boot, out);
      handle(out, true);
    }
    while (const std::optional<link::LocalModel> m = server_->pop_model()) {
      if (!take_model(*m, t)) {
        session_->stop(out);
        handle(out, false);
        ended = "journal-failed";
        status = 1;
        break;
      }
    }
    while (const std::optional<link::Status> s = server_->pop_status()) {
      max_acked_seen_ = std::max<std::uint64_t>(max_acked_seen_, s->get(link::StatusCounter::kModelsAcked));
      const bool protective = (s->faults & link::fault::kProtectiveStop) != 0;
      protective_stops_ = s->get(link::StatusCounter::kProtectiveStops);
      if (protective != protective_stop_) {
        protective_stop_ = protective;
        if (protective) {
          spdlog::warn("robot protective stop engaged ({} so far): a return inside its stopping field, base at rest",
                       protective_stops_);
        } else {
          spdlog::info("robot protective stop cleared by a new command");
        }
      }
      session_->on_status(t, explorer::StatusEvent{to_layout(s->odometry), s->state, s->faults}, out);
      handle(out, true);
      const core::Vec2 p = session_->robot_pose().translation();
      if (trail_.empty() || core::norm(trail_.back() - p) > 0.05) trail_.push_back(p);
    }
    while (server_->pop_command_ack()) {
    }
    while (const std::optional<monitor::UserRequest> u = hub_->pop_request()) {
      session_->on_request(t, to_request(*u), out);
      handle(out, true);
    }
    session_->on_tick(t, out);
    handle(out, true);
    if (session_->message() != last_message_) {
      last_message_ = session_->message();
      spdlog::info("{}: {}", explorer::describe(session_->phase()), last_message_);
    }
    if (t - last_publish_ >= 0.2) {
      publish();
      last_publish_ = t;
    }
    if (session_->finished() && ended.empty()) ended = session_->stop_reason();
  }
  flush_link(0.3);
  publish();
  if (!write_outputs(ended)) status = status == 0 ? 1 : status;
  spdlog::info("done: {} ({} views, {:.2f} m)", ended, session_->views(), session_->path_m());
  return status;
}

bool NbvProcess::write_outputs(const std::string& ended) {
  std::error_code ec;
  fs::create_directories(out_dir_, ec);
  bool ok = true;
  {
    std::ofstream f(out_dir_ / "layout.json");
    layout::write_model_json(session_->model(), f);
    ok = ok && static_cast<bool>(f);
  }
  {
    std::ofstream f(out_dir_ / "layout.svg");
    layout::write_svg(session_->model(), f);
    ok = ok && static_cast<bool>(f);
  }
  const link::LinkServer::Counters& lc = server_->counters();
  nlohmann::json r;
  r["ended"] = ended;
  r["views"] = session_->views();
  r["path_m"] = session_->path_m();
  r["coverage"] = nullptr;    // unknown here: nbvscout-eval computes it from layout.json and the floor plan
  r["wall_time_s"] = now();
  r["collisions"] = nullptr;  // unknown here: the simulator reports them
  r["failed_goals"] = session_->failed_goals().size();
  nlohmann::json sensing = nlohmann::json::array();  // each 360 deg view's robot position, F's frame
  for (const core::Vec2& p : session_->visited()) sensing.push_back({p.x, p.y});
  r["sensing_positions"] = sensing;
  r["robot_boots"] = session_->robot_boots();
  r["relocalisations"] = session_->relocalisations();
  r["relocalisation_failures"] = session_->relocalisation_failures();
  r["models_received"] = models_received_;
  r["models_duplicate"] = lc.models_duplicate;
  r["link"] = {{"sessions_activated", lc.sessions_activated}, {"frames_received", lc.frames_received},
               {"models_delivered", lc.models_delivered}, {"statuses", lc.statuses},
               {"rejected_bad_tag", lc.rejected_bad_tag}, {"rejected_bad_payload", lc.rejected_bad_payload},
               {"rejected_old_sequence", lc.rejected_old_sequence}, {"protocol_errors", lc.protocol_errors},
               {"commands_sent", lc.commands_sent}, {"command_acks", lc.command_acks}, {"timeouts", lc.timeouts},
               {"last_rejection", std::string(server_->last_rejection())}};
  r["model_gaps"] = lc.model_gaps;
  r["models_merged"] = session_->models_merged();
  r["models_streamed"] = session_->models_streamed();
  r["models_tracked"] = session_->models_tracked();
  r["models_gated"] = session_->models_gated();
  r["models_bad"] = models_bad_;
  r["models_replayed"] = models_replayed_;
  r["models_reprocessed"] = models_reprocessed_;
  r["last_model_seq"] = last_model_seq_;
  r["journaled_model_seqs"] = journaled_seqs_;
  r["robot_models_acked_max"] = max_acked_seen_;
  r["journal_records"] = journal_->records_appended();
  r["journal_bytes"] = journal_->bytes();
  r["session_records_replayed"] = session_replayed_;
  const layout::TerminationReport term = session_->model().region.termination(config_.planner.max_free_edge_m);
  r["free_edges_left"] = term.free_edges_over;
  r["longest_free_edge_m"] = term.longest_free_edge_m;
  // The free edges over the threshold that no reachable position observes, and why (nbv::FreeEdgeCloser).
  nlohmann::json closed = nlohmann::json::array();
  for (const nbv::ClosedEdge& c : session_->closed_edges()) {
    closed.push_back({{"a", {c.a.x, c.a.y}}, {"b", {c.b.x, c.b.y}}, {"length_m", core::norm(c.b - c.a)},
                      {"reason", nbv::describe(c.reason)},
                      {"best_incidence_deg", c.best_incidence_rad * 180.0 / std::numbers::pi}});
  }
  r["closed_free_edges"] = closed;
  // The pose graph of the views (layout::ViewGraph, issue 17).
  r["pose_graph"] = {{"views", session_->graph().nodes()},
                     {"edges", session_->graph().edges().size()},
                     {"loop_closures", session_->graph().loop_edges()},
                     {"loops_gated", session_->graph().loops_gated()},
                     {"optimisations", session_->optimisations()},
                     {"last_max_shift_m", session_->last_optimisation().max_shift_m}};
  {
    std::ofstream f(out_dir_ / "report.json");
    f << r.dump(1) << "\n";
    ok = ok && static_cast<bool>(f);
  }
  if (!ok) spdlog::error("cannot write the outputs into {}", out_dir_.string());
  std::printf("nbvscout-nbv: done %s views %u path_m %.2f wall_time_s %.1f out %s\n", ended.c_str(),
              session_->views(), session_->path_m(), now(),
              out_dir_.string().c_str());
  std::fflush(stdout);
  return ok;
}

}  // namespace nbvscout::nbv_app
