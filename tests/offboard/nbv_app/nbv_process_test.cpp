// nbvscout-nbv end to end: the real simulator (world, LMS emulator on a
// pty, drives on the virtual CAN bus), the real nbvscout-onboard and the
// real nbvscout-nbv over the authenticated TCP link on loopback, on the
// small two-room floor plan: explored to the termination test with the
// coverage the ground truth gives (computed outside the process, by
// sim/eval and nbvscout-eval, from the layouts it writes) and no collision;
// then killed (SIGKILL)
// in the middle of a run and restarted on its journal, losing no acked model
// and reporting the whole path the robot drove.
#include <gtest/gtest.h>
#include <httplib.h>
#include <nlohmann/json.hpp>

#include <sys/stat.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>
#include <regex>
#include <string>
#include <thread>

#include "offboard/layout/model_json.hpp"
#include "offboard/nbv_app/offboard_config.hpp"
#include "sim/eval/ground_truth_coverage.hpp"
#include "tests/support/child_process.hpp"

namespace {

namespace fs = std::filesystem;
using nbvscout::onboard_test::Child;
using Clock = std::chrono::steady_clock;

const std::string kSrc = NBVSCOUT_SOURCE_DIR;
const std::string kMap = kSrc + "/sim/world/maps/two_rooms.yaml";
const std::string kStart = "1.5,1.75,0";
const nbvscout::core::Pose2 kStartPose{1.5, 1.75, 0.0};

class NbvProcessTest : public ::testing::Test {
 protected:
  void SetUp() override {
    char tmpl[] = "/tmp/nbv-e2e-XXXXXX";
    ASSERT_NE(::mkdtemp(tmpl), nullptr);
    dir_ = tmpl;
    std::mt19937_64 rng(std::random_device{}());
    {
      std::ofstream key(dir_ / "link.key");
      for (int i = 0; i < 32; ++i) {
        char b[3];
        std::snprintf(b, sizeof b, "%02x", static_cast<unsigned>(rng() & 0xFFU));
        key << b;
      }
    }
    ::chmod((dir_ / "link.key").c_str(), 0600);
    bus_ = "nbv-e2e-" + std::to_string(::getpid());
    std::ofstream off(dir_ / "offboard.yaml");
    off << "link:\n  file: " << kSrc << "/config/link.yaml\n  link:\n    listen_host: 127.0.0.1\n    key_file: "
        << (dir_ / "link.key").string() << "\n"
        << "layout:\n  file: " << kSrc << "/config/layout.yaml\n"
        << "planner:\n  file: " << kSrc << "/config/planner.yaml\n"
        << "explorer:\n  goal_timeout_s: 40.0\n"
        << "journal:\n  path: " << (dir_ / "journal").string() << "\n"
        << "output:\n  dir: " << (dir_ / "out").string() << "\n"
        << "monitor:\n  port: 0\n";
  }
  void TearDown() override {
    onboard_.stop(SIGINT);
    sim_.stop(SIGINT);
    if (!::testing::Test::HasFailure()) fs::remove_all(dir_);
  }

  void pump() {
    (void)sim_.output();
    (void)onboard_.output();
    (void)nbv_.output();
  }

  // Waits (pumping every child's output) until `line` appears in `c`'s output.
  bool wait_for(Child& c, const std::string& text, double timeout_s, std::size_t from = 0) {
    const auto end = Clock::now() + std::chrono::duration<double>(timeout_s);
    while (Clock::now() < end) {
      pump();
      if (c.output().find(text, from) != std::string::npos) return true;
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    return false;
  }

  void start_sim() {
    ASSERT_TRUE(sim_.start({NBVSCOUT_SIM, "--config", kSrc + "/config/sim.yaml", "--map", kMap, "--start", kStart,
                            "--link", (dir_ / "lms0").string(), "--backend", "virtual", "--interface", bus_}));
    ASSERT_TRUE(wait_for(sim_, "\"type\":\"started\"", 20.0)) << sim_.output();
  }

  // Starts nbvscout-nbv on `port` (0: any) and returns the port it listens on.
  std::uint16_t start_nbv(Child& nbv, std::uint16_t port) {
    EXPECT_TRUE(nbv.start({NBVSCOUT_NBV, "--config", (dir_ / "offboard.yaml").string(), "--link-port",
                           std::to_string(port)},
                          true));
    if (!wait_for(nbv, "link listening on 127.0.0.1:", 20.0)) return 0;
    std::smatch m;
    const std::string out = nbv.output();
    if (!std::regex_search(out, m, std::regex("link listening on 127\\.0\\.0\\.1:([0-9]+)"))) return 0;
    return static_cast<std::uint16_t>(std::stoi(m[1].str()));
  }

  void start_onboard(std::uint16_t port) {
    std::ofstream r(dir_ / "robot.yaml");
    r << "sick:\n  file: " << kSrc << "/config/sick.yaml\n  sick:\n    device: " << (dir_ / "lms0").string() << "\n"
      << "base:\n  file: " << kSrc << "/config/base.yaml\n  can:\n    backend: virtual\n    interface: " << bus_
      << "\n  control:\n    command_timeout_s: 1.0\n"
      << "link:\n  file: " << kSrc << "/config/link.yaml\n  link:\n    server_host: 127.0.0.1\n    server_port: " << port
      << "\n    key_file: " << (dir_ / "link.key").string() << "\n"
      << "sensing:\n  file: " << kSrc << "/config/sensing.yaml\n"
      << "protective_stop:\n  file: " << kSrc << "/config/protective_stop.yaml\n"
      << "runtime:\n  tick_period_s: 0.005\n  sched_fifo: false\n  sched_priority: 50\n  mlockall: false\n  cpu: -1\n"
      << "  scan_queue: 8\n  stop_timeout_s: 2.0\n  view_settle_s: 0.2\n  lock_dir: " << dir_.string() << "\n";
    r.close();
    ASSERT_TRUE(onboard_.start({NBVSCOUT_ONBOARD, "--config", (dir_ / "robot.yaml").string()}, true));
  }

  // Waits for `nbv` to exit; its exit status, or -1 on timeout.
  int wait_exit(Child& nbv, double timeout_s) {
    const auto end = Clock::now() + std::chrono::duration<double>(timeout_s);
    while (Clock::now() < end) {
      pump();
      if (const std::optional<int> st = nbv.wait(0.05)) return *st;
    }
    return -1;
  }

  // The ground-truth coverage of a layout nbvscout-nbv wrote (sim/eval), with
  // the robot radius of its configuration; -1 when something does not load.
  double coverage_of(const fs::path& layout_json) {
    std::string error;
    const std::optional<nbvscout::nbv_app::OffboardConfig> c =
        nbvscout::nbv_app::load_offboard_config(dir_ / "offboard.yaml", error);
    if (!c) {
      ADD_FAILURE() << error;
      return -1.0;
    }
    const std::optional<nbvscout::eval::GroundTruthCoverage> truth =
        nbvscout::eval::GroundTruthCoverage::load(kMap, kStartPose, c->planner.path.robot_radius_m, error);
    if (!truth) {
      ADD_FAILURE() << error;
      return -1.0;
    }
    std::ifstream in(layout_json);
    nbvscout::layout::LayoutModel model;
    if (!nbvscout::layout::read_model_json(in, model, error)) {
      ADD_FAILURE() << layout_json << ": " << error;
      return -1.0;
    }
    return truth->of(model);
  }

  nlohmann::json report() {
    std::ifstream in(dir_ / "out" / "report.json");
    return nlohmann::json::parse(in, nullptr, false);
  }

  // The simulator's odometer (m) in its latest state line; 0 before any.
  double odometer() {
    const std::string& so = sim_.output();
    const std::size_t at = so.rfind("\"odometer_m\":");
    return at == std::string::npos ? 0.0 : std::strtod(so.c_str() + at + 13, nullptr);
  }

  static std::size_t count(const std::string& text, const std::string& what) {
    std::size_t n = 0;
    for (std::size_t p = text.find(what); p != std::string::npos; p = text.find(what, p + 1)) ++n;
    return n;
  }

  fs::path dir_;
  std::string bus_;
  Child sim_;
  Child onboard_;
  Child nbv_;
};

TEST_F(NbvProcessTest, ExploresTheTwoRoomsToCompletion) {
  start_sim();
  const std::uint16_t port = start_nbv(nbv_, 0);
  ASSERT_NE(port, 0U) << nbv_.output();
  start_onboard(port);
  // The monitor's hooks reach the session: its state, a refused goal, pause and resume.
  std::smatch m;
  const std::string head = nbv_.output();
  ASSERT_TRUE(std::regex_search(head, m, std::regex("monitor at http://127\\.0\\.0\\.1:([0-9]+)/\\?token=([0-9a-f]+)")))
      << head;
  httplib::Client monitor("127.0.0.1", std::stoi(m[1].str()));
  monitor.set_default_headers({{"Authorization", "token " + m[2].str()}});  // a script: the token in a header
  monitor.set_read_timeout(5, 0);
  ASSERT_TRUE(wait_for(nbv_, "nbvscout-nbv: view 1 ", 90.0)) << nbv_.output();
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  const httplib::Result state = monitor.Get("/api/state");
  ASSERT_TRUE(state) << "monitor unreachable";
  const nlohmann::json st = nlohmann::json::parse(state->body, nullptr, false);
  ASSERT_TRUE(st.is_object()) << state->body;
  EXPECT_GE(st["views"].get<int>(), 1);
  EXPECT_TRUE(st["robot_connected"].get<bool>());
  EXPECT_FALSE(st["region"].empty());
  EXPECT_FALSE(st.contains("coverage")) << "the NBV process knows no ground truth";
  // Its first view's layout, written for the evaluation.
  const double first = coverage_of(dir_ / "out" / "views" / "view-001.json");
  EXPECT_GT(first, 0.2);
  const httplib::Result refused = monitor.Post("/api/goal", R"({"x": 40.0, "y": -30.0})", "application/json");
  ASSERT_TRUE(refused);
  EXPECT_EQ(refused->status, 409) << refused->body;
  EXPECT_NE(refused->body.find("outside"), std::string::npos) << refused->body;
  const httplib::Result paused = monitor.Post("/api/pause", "", "application/json");
  ASSERT_TRUE(paused);
  EXPECT_EQ(paused->status, 200) << paused->body;
  std::this_thread::sleep_for(std::chrono::milliseconds(500));
  const httplib::Result during = monitor.Get("/api/state");
  ASSERT_TRUE(during);
  EXPECT_EQ(nlohmann::json::parse(during->body, nullptr, false)["phase"], "paused") << during->body;
  const httplib::Result resumed = monitor.Post("/api/resume", "", "application/json");
  ASSERT_TRUE(resumed);
  EXPECT_EQ(resumed->status, 200) << resumed->body;
  const int status = wait_exit(nbv_, 150.0);
  ASSERT_EQ(status, 0) << nbv_.output() << onboard_.output();
  const nlohmann::json r = report();
  ASSERT_TRUE(r.is_object());
  EXPECT_EQ(r["ended"], "complete");
  EXPECT_TRUE(r["coverage"].is_null());
  const double final_coverage = coverage_of(dir_ / "out" / "layout.json");
  EXPECT_GE(final_coverage, 0.95);
  EXPECT_GE(final_coverage, first);
  EXPECT_GE(r["views"].get<int>(), 2);
  EXPECT_GT(r["path_m"].get<double>(), 0.5);
  EXPECT_EQ(count(nbv_.output(), "nbvscout-nbv: view "), r["views"].get<std::size_t>());
  // One layout per view, the last one the final layout; nbvscout-eval (the
  // demo's) prints the same figure as the library.
  char last[32];
  std::snprintf(last, sizeof last, "view-%03d.json", r["views"].get<int>());
  EXPECT_NE(nbv_.output().find(std::string("layout ") + (dir_ / "out" / "views" / last).string()), std::string::npos);
  EXPECT_EQ(coverage_of(dir_ / "out" / "views" / last), final_coverage);
  Child eval;
  ASSERT_TRUE(eval.start({NBVSCOUT_EVAL, "coverage", "--config", (dir_ / "offboard.yaml").string(), "--map", kMap,
                          "--start", kStart, "--layout", (dir_ / "out" / "layout.json").string()},
                         true));
  ASSERT_EQ(eval.wait(30.0).value_or(-1), 0) << eval.output();
  EXPECT_EQ(eval.output(), "coverage " + std::to_string(final_coverage) + "\n");
  // ... and the walls' figure the demo prints last: every solid edge within
  // a robot radius of a true wall, and the solid length about the rooms'.
  Child walls;
  ASSERT_TRUE(walls.start({NBVSCOUT_EVAL, "walls", "--map", kMap, "--start", kStart, "--layout",
                           (dir_ / "out" / "layout.json").string()},
                          true));
  ASSERT_EQ(walls.wait(30.0).value_or(-1), 0) << walls.output();
  double max_m = -1.0;
  double beyond_m = -1.0;
  double solid_m = -1.0;
  ASSERT_EQ(std::sscanf(walls.output().c_str(), "wall_deviation_max_m %lf beyond_tolerance_m %lf solid_m %lf", &max_m,
                        &beyond_m, &solid_m),
            3)
      << walls.output();
  EXPECT_GE(max_m, 0.0);
  EXPECT_LT(max_m, 0.25);
  EXPECT_GE(beyond_m, 0.0);
  EXPECT_LE(beyond_m, solid_m);
  EXPECT_GT(solid_m, 5.0);
  EXPECT_EQ(r["models_bad"], 0);
  EXPECT_TRUE(fs::file_size(dir_ / "out" / "layout.json") > 100);
  EXPECT_TRUE(fs::file_size(dir_ / "out" / "layout.svg") > 100);
  pump();
  EXPECT_EQ(count(sim_.output(), "\"type\":\"collision\""), 0U);
  onboard_.stop(SIGINT);
  sim_.stop(SIGINT);
  EXPECT_EQ(sim_.wait(1.0).value_or(-1), 0) << "nbvscout-sim exits 3 after a collision";
  // A restart on the finished journal rebuilds the very same model, and ends at once.
  const auto read = [](const fs::path& p) {
    std::ifstream in(p);
    return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  };
  const std::string before = read(dir_ / "out" / "layout.json");
  Child again;
  ASSERT_TRUE(again.start({NBVSCOUT_NBV, "--config", (dir_ / "offboard.yaml").string(), "--link-port", "0", "--out",
                           (dir_ / "replayed").string()},
                          true));
  ASSERT_EQ(wait_exit(again, 30.0), 0) << again.output();
  EXPECT_EQ(read(dir_ / "replayed" / "layout.json"), before);
  std::ifstream rin(dir_ / "replayed" / "report.json");
  const nlohmann::json rr = nlohmann::json::parse(rin, nullptr, false);
  EXPECT_EQ(rr["views"], r["views"]);
  EXPECT_EQ(rr["models_replayed"], r["models_received"]);
}

TEST_F(NbvProcessTest, KilledMidRunRestartsOnItsJournalAndLosesNoAckedModel) {
  start_sim();
  const std::uint16_t port = start_nbv(nbv_, 0);
  ASSERT_NE(port, 0U) << nbv_.output();
  start_onboard(port);
  // Kill it while it drives to the second view, once the robot has driven
  // 1 m since the first view's progress line (the simulator's odometer).
  ASSERT_TRUE(wait_for(nbv_, "nbvscout-nbv: view 1 ", 90.0)) << nbv_.output();
  const double at_view = odometer();
  const auto t_kill = Clock::now() + std::chrono::seconds(30);
  while (Clock::now() < t_kill && odometer() < at_view + 1.0) {
    pump();
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  ASSERT_GE(odometer(), at_view + 1.0) << "the robot did not drive after the first view";
  nbv_.signal(SIGKILL);
  EXPECT_EQ(wait_exit(nbv_, 5.0), 128 + SIGKILL);
  EXPECT_FALSE(fs::exists(dir_ / "out" / "report.json"));
  EXPECT_GT(fs::file_size(dir_ / "journal"), 0U);
  // The robot stands still (motion watchdog) and keeps reconnecting meanwhile.
  const auto t_restart = Clock::now() + std::chrono::seconds(2);
  while (Clock::now() < t_restart) {
    pump();
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  Child second;
  ASSERT_EQ(start_nbv(second, port), port) << second.output();
  const int status = wait_exit(second, 150.0);
  ASSERT_EQ(status, 0) << second.output();
  const nlohmann::json r = report();
  ASSERT_TRUE(r.is_object());
  EXPECT_EQ(r["ended"], "complete");
  EXPECT_GE(coverage_of(dir_ / "out" / "layout.json"), 0.95);
  EXPECT_GE(r["models_replayed"].get<int>(), 4);  // at least the first view
  EXPECT_GE(r["views"].get<int>(), 2);
  EXPECT_EQ(r["link"]["models_delivered"].get<std::uint64_t>() + r["models_replayed"].get<std::uint64_t>(),
            r["journaled_model_seqs"].size());
  // Every model the robot numbered is in the journal, in order, once: no
  // acked model is missing, and none was merged twice.
  const std::vector<std::uint32_t> seqs = r["journaled_model_seqs"].get<std::vector<std::uint32_t>>();
  ASSERT_FALSE(seqs.empty());
  for (std::size_t i = 0; i < seqs.size(); ++i) EXPECT_EQ(seqs[i], i + 1) << "at " << i;
  EXPECT_EQ(r["model_gaps"], 0);
  // What the robot says it had acked when the run ended is all in the
  // journal. Its last Status lags the journal by the models still in flight:
  // a view's four stops, or the scans it streams while tracking (5/s) over
  // a status period and the 0.3 s the process flushes the link at the end.
  EXPECT_LE(r["robot_models_acked_max"].get<std::uint64_t>(), seqs.size());
  EXPECT_GE(r["robot_models_acked_max"].get<std::uint64_t>(), seqs.size() - 8);
  pump();
  EXPECT_EQ(count(sim_.output(), "\"type\":\"collision\""), 0U);
  // path_m is journaled: the restarted process reports the whole path the
  // robot drove, as the simulator's odometer measured it (issue 13).
  onboard_.stop(SIGINT);
  sim_.stop(SIGINT);
  const std::string& so = sim_.output();
  const std::size_t at = so.rfind("{\"type\":\"stopped\"");
  ASSERT_NE(at, std::string::npos) << so.substr(so.size() > 2000 ? so.size() - 2000 : 0);
  const nlohmann::json stopped = nlohmann::json::parse(so.substr(at, so.find('\n', at) - at), nullptr, false);
  ASSERT_TRUE(stopped.is_object());
  const double odometer = stopped["odometer_m"].get<double>();
  std::printf("path_m %.2f against the simulator's odometer %.2f m\n", r["path_m"].get<double>(), odometer);
  EXPECT_NEAR(r["path_m"].get<double>(), odometer, 0.1 * odometer);
}

TEST_F(NbvProcessTest, AJournalErrorNamesItsPathOnce) {
  fs::create_directory(dir_ / "journal");  // not a file: the journal cannot be opened
  Child nbv;
  ASSERT_TRUE(nbv.start({NBVSCOUT_NBV, "--config", (dir_ / "offboard.yaml").string(), "--no-monitor"}, true));
  EXPECT_EQ(wait_exit(nbv, 10.0), 1);
  const std::string out = nbv.output();
  EXPECT_EQ(count(out, (dir_ / "journal").string()), 1U) << out;
  EXPECT_NE(out.find("journal " + (dir_ / "journal").string() + ": cannot open"), std::string::npos) << out;
}

TEST_F(NbvProcessTest, SigintAndSigtermEndTheRunWithItsOutputs) {
  for (const int sig : {SIGINT, SIGTERM}) {
    Child nbv;
    ASSERT_NE(start_nbv(nbv, 0), 0U) << nbv.output();
    nbv.signal(sig);
    ASSERT_EQ(wait_exit(nbv, 10.0), 0) << nbv.output();
    const nlohmann::json r = report();
    ASSERT_TRUE(r.is_object());
    EXPECT_EQ(r["ended"], "signal");
    EXPECT_EQ(r["views"], 0);
    fs::remove_all(dir_ / "out");
  }
}

TEST_F(NbvProcessTest, ABadConfigIsRefusedWithTheKey) {
  {
    std::ofstream f(dir_ / "offboard.yaml", std::ios::app);
    f << "explorer_typo: 1\n";
  }
  Child nbv;
  ASSERT_TRUE(nbv.start({NBVSCOUT_NBV, "--config", (dir_ / "offboard.yaml").string()}, true));
  EXPECT_EQ(wait_exit(nbv, 10.0), 2);
  EXPECT_NE(nbv.output().find("explorer_typo: unknown key"), std::string::npos) << nbv.output();
}

}  // namespace
