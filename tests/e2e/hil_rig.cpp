#include "tests/e2e/hil_rig.hpp"

#include "offboard/layout/model_json.hpp"
#include "offboard/nbv_app/offboard_config.hpp"
#include "sim/eval/ground_truth_coverage.hpp"

#include <sys/stat.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <random>
#include <regex>
#include <sstream>
#include <thread>

namespace nbvscout::e2e_test {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

namespace {
const std::string kSrc = NBVSCOUT_SOURCE_DIR;
}

HilRig::HilRig(std::string map, core::Pose2 start) : map_(std::move(map)), start_(start) {
  char tmpl[] = "/tmp/nbvscout-e2e-XXXXXX";
  if (::mkdtemp(tmpl) == nullptr) return;
  dir_ = tmpl;
  std::random_device rd;
  std::mt19937_64 rng(rd());
  {
    std::ofstream key(dir_ / "link.key");
    for (int i = 0; i < 32; ++i) {
      char b[3];
      std::snprintf(b, sizeof b, "%02x", static_cast<unsigned>(rng() & 0xFFU));
      key << b;
    }
  }
  ::chmod((dir_ / "link.key").c_str(), 0600);
  bus_ = "nbvscout-e2e-" + std::to_string(::getpid()) + "-" + std::to_string(rng() % 100000U);
  write_offboard_config();
}

void HilRig::set_planner_strategy(const std::string& strategy) {
  strategy_ = strategy;
  write_offboard_config();
}

void HilRig::write_offboard_config() {
  std::ofstream off(dir_ / "offboard.yaml");
  off << "link:\n  file: " << kSrc << "/config/link.yaml\n  link:\n    listen_host: 127.0.0.1\n    key_file: "
      << (dir_ / "link.key").string() << "\n"
      << "layout:\n  file: " << kSrc << "/config/layout.yaml\n"
      << "planner:\n  file: " << kSrc << "/config/planner.yaml\n"
      << (strategy_.empty() ? std::string() : "  strategy: " + strategy_ + "\n")
      << "explorer:\n  goal_timeout_s: 40.0\n"
      << "journal:\n  path: " << (dir_ / "journal").string() << "\n"
      << "output:\n  dir: " << (dir_ / "out").string() << "\n"
      << "monitor:\n  port: 0\n";
}

HilRig::~HilRig() {
  stop_all();
  if (!dir_.empty()) {
    std::error_code ec;
    fs::remove_all(dir_, ec);
  }
}

void HilRig::set_sim_overrides(const std::string& yaml) {
  std::ofstream f(dir_ / "sim.yaml");
  f << "file: " << kSrc << "/config/sim.yaml\n" << yaml;
  sim_config_ = (dir_ / "sim.yaml").string();
}

bool HilRig::start_sim(std::string& error) {
  char start[96];
  std::snprintf(start, sizeof start, "%.6f,%.6f,%.6f", start_.x, start_.y, start_.theta);
  const std::string config = sim_config_.empty() ? kSrc + "/config/sim.yaml" : sim_config_;
  if (!sim_.start({NBVSCOUT_SIM, "--config", config, "--map", map_, "--start", start, "--link",
                   (dir_ / "lms0").string(), "--backend", "virtual", "--interface", bus_})) {
    error = "nbvscout-sim did not start";
    return false;
  }
  if (!wait_for(sim_, "\"type\":\"started\"", std::chrono::seconds(20))) {
    error = "nbvscout-sim did not report started: " + sim_.output();
    return false;
  }
  return true;
}

bool HilRig::start_nbv(Child& nbv, std::uint16_t port, std::string& error, const std::vector<std::string>& extra) {
  std::vector<std::string> argv{NBVSCOUT_NBV, "--config", (dir_ / "offboard.yaml").string(), "--link-port",
                                std::to_string(port)};
  argv.insert(argv.end(), extra.begin(), extra.end());
  if (!nbv.start(argv, true)) {
    error = "nbvscout-nbv did not start";
    return false;
  }
  if (!wait_for(nbv, "link listening on 127.0.0.1:", std::chrono::seconds(20))) {
    error = "nbvscout-nbv did not listen: " + nbv.output();
    return false;
  }
  std::smatch m;
  const std::string out = nbv.output();
  if (!std::regex_search(out, m, std::regex("link listening on 127\\.0\\.0\\.1:([0-9]+)"))) {
    error = "no port in: " + out;
    return false;
  }
  link_port_ = static_cast<std::uint16_t>(std::stoi(m[1].str()));
  return true;
}

bool HilRig::start_onboard(std::uint16_t server_port, std::string& error) {
  std::ofstream r(dir_ / "robot.yaml");
  r << "sick:\n  file: " << kSrc << "/config/sick.yaml\n  sick:\n    device: " << (dir_ / "lms0").string() << "\n"
    << "base:\n  file: " << kSrc << "/config/base.yaml\n  can:\n    backend: virtual\n    interface: " << bus_
    << "\n  control:\n    command_timeout_s: 1.0\n"
    << "link:\n  file: " << kSrc << "/config/link.yaml\n  link:\n    server_host: 127.0.0.1\n    server_port: "
    << server_port << "\n    key_file: " << (dir_ / "link.key").string() << "\n"
    << "sensing:\n  file: " << kSrc << "/config/sensing.yaml\n"
    << "protective_stop:\n  file: " << kSrc << "/config/protective_stop.yaml\n"
    << "runtime:\n  tick_period_s: 0.005\n  sched_fifo: false\n  sched_priority: 50\n  mlockall: false\n  cpu: -1\n"
    << "  scan_queue: 8\n  stop_timeout_s: 2.0\n  view_settle_s: 0.2\n  lock_dir: " << dir_.string() << "\n";
  r.close();
  if (!onboard_.start({NBVSCOUT_ONBOARD, "--config", (dir_ / "robot.yaml").string()}, false)) {
    error = "nbvscout-onboard did not start";
    return false;
  }
  return true;
}

std::optional<int> HilRig::kill_onboard() {
  onboard_.signal(SIGKILL);
  const std::optional<int> status = onboard_.wait(5.0);
  onboard_.stop(SIGKILL);  // closes its pipes; output() keeps what it wrote
  return status;
}

std::string HilRig::monitor_url(Child& nbv) {
  std::smatch m;
  const std::string out = nbv.output();
  const std::regex url("monitor at (http://127\\.0\\.0\\.1:[0-9]+/\\?token=[0-9a-fA-F]+)");
  if (!std::regex_search(out, m, url)) return {};
  return m[1].str();
}

void HilRig::pump() {
  (void)sim_.output();
  (void)onboard_.output();
  (void)nbv_.output();
}

void HilRig::pump_for(std::chrono::milliseconds d) {
  const auto end = Clock::now() + d;
  while (Clock::now() < end) {
    pump();
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
}

bool HilRig::wait_for(Child& c, const std::string& text, std::chrono::milliseconds timeout, std::size_t from) {
  const auto end = Clock::now() + timeout;
  while (Clock::now() < end) {
    pump();
    if (c.output().find(text, from) != std::string::npos) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  return false;
}

std::optional<int> HilRig::wait_exit(Child& c, std::chrono::milliseconds timeout) {
  const auto end = Clock::now() + timeout;
  while (Clock::now() < end) {
    pump();
    if (const std::optional<int> st = c.wait(0.05)) return st;
  }
  return std::nullopt;
}

std::optional<nlohmann::json> HilRig::latest_sim_state() {
  const std::string& out = sim_.output();
  const std::size_t at = out.rfind("{\"type\":\"state\"");
  if (at == std::string::npos) return std::nullopt;
  const std::size_t end = out.find('\n', at);
  if (end == std::string::npos) {  // the newest line is not complete yet: the one before
    if (at == 0) return std::nullopt;
    const std::size_t prev = out.rfind("{\"type\":\"state\"", at - 1);
    if (prev == std::string::npos) return std::nullopt;
    nlohmann::json j = nlohmann::json::parse(out.substr(prev, at - prev), nullptr, false);
    if (j.is_discarded()) return std::nullopt;
    return j;
  }
  nlohmann::json j = nlohmann::json::parse(out.substr(at, end - at), nullptr, false);
  if (j.is_discarded()) return std::nullopt;
  return j;
}

core::Vec2 HilRig::map_to_layout(core::Vec2 p) const {
  const double c = std::cos(start_.theta);
  const double s = std::sin(start_.theta);
  const core::Vec2 d{p.x - start_.x, p.y - start_.y};
  return {c * d.x + s * d.y, -s * d.x + c * d.y};
}

core::Vec2 HilRig::layout_to_map(core::Vec2 p) const {
  const core::Pose2 q = world::compose(start_, core::Pose2{p.x, p.y, 0.0});
  return {q.x, q.y};
}

std::size_t HilRig::count_type(const std::string& out, const std::string& type) {
  const std::string what = "\"type\":\"" + type + "\"";
  std::size_t n = 0;
  for (std::size_t p = out.find(what); p != std::string::npos; p = out.find(what, p + 1)) ++n;
  return n;
}

nlohmann::json HilRig::report() const {
  std::ifstream in(dir_ / "out" / "report.json");
  return nlohmann::json::parse(in, nullptr, false);
}

std::optional<double> HilRig::coverage(std::string& error) const {
  const std::optional<nbv_app::OffboardConfig> c = nbv_app::load_offboard_config(dir_ / "offboard.yaml", error);
  if (!c) return std::nullopt;
  const std::optional<eval::GroundTruthCoverage> truth = eval::GroundTruthCoverage::load(
      map_, core::Pose2{start_.x, start_.y, start_.theta}, c->planner.path.robot_radius_m, error);
  if (!truth) return std::nullopt;
  std::ifstream in(dir_ / "out" / "layout.json");
  layout::LayoutModel model;
  if (!layout::read_model_json(in, model, error)) return std::nullopt;
  return truth->of(model);
}

nlohmann::json HilRig::onboard_report() {
  std::istringstream lines(onboard_.output());
  nlohmann::json last;
  for (std::string line; std::getline(lines, line);) {
    if (line.rfind("{\"stopped_cleanly\"", 0) == 0) last = nlohmann::json::parse(line, nullptr, false);
  }
  return last;
}

std::optional<int> HilRig::stop_robot() {
  onboard_.stop(SIGINT);
  sim_.stop(SIGINT);
  return sim_.wait(0.0);
}

void HilRig::print_tails(std::ostream& out, std::size_t bytes) {
  const auto tail = [bytes](const std::string& s) { return s.size() > bytes ? s.substr(s.size() - bytes) : s; };
  out << "--- nbvscout-sim\n" << tail(sim_.output()) << "\n--- nbvscout-onboard\n" << tail(onboard_.output())
      << "\n--- nbvscout-nbv\n" << tail(nbv_.output()) << "\n";
}

void HilRig::stop_all() {
  nbv_.stop(SIGKILL);
  onboard_.stop(SIGINT);
  sim_.stop(SIGINT);
}

}  // namespace nbvscout::e2e_test
